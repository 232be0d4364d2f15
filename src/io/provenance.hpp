// Provenance: what an output records of how it was made (README, "File formats"), beside the
// tool's parameters: the build (git describe of the sources, or the release version), the
// libraries it was built with, and the SHA-256 of every input file.
#pragma once
#include <string>
#include <vector>

namespace fibnet {

// "git describe --always --dirty" of the sources the tool was built from, read from the build
// record beside the executable (fibnet-build.txt, written by every build); "release <version>"
// when it was built from a tarball, or "unknown (no build record beside the tool)".
std::string build_description();

// "nettle 3.8": the version of io's own library (the SHA-256), as compiled against. The tools'
// whole list (app/cli.hpp, library_versions) takes each layer's own.
std::string nettle_version();

// The SHA-256 of a file's bytes, in hex (nettle); throws InputError if it cannot be read.
std::string sha256_file(const std::string& path);
// The SHA-256 of an input as the tool read it: of the bytes its parser consumed, in that pass
// (sha256_as_read: a pipe, or a file replaced since, records what was parsed); of the file as
// it is now only if the tool did not read it to its end.
std::string sha256_input(const std::string& path);
// The SHA-256 of a list of inputs: of their "<sha256_input>  <path>" lines (sha256sum's format).
std::string sha256_files(const std::vector<std::string>& paths);

}  // namespace fibnet
