# The project's checks as a user's CI runs them, in a Debian 12 container: the unit, pipeline
# and reduced-reproduction tests, then the whole study regenerated from raw seeds and compared
# with the committed figures and README tables (make verify). The Makefile installs what is
# missing (pipeline/install-deps.sh, apt-get as root).
name: ci
on: [push, pull_request]
jobs:
  test-and-verify:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - run: apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates make
      - uses: actions/checkout@v4
      - run: git config --global --add safe.directory "$GITHUB_WORKSPACE"
      - run: make test
      - run: make verify
