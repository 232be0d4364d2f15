# Writes OUT (fibnet-build.txt): one line, "git describe --always --dirty" of the sources in SRC,
# or "release VERSION" where SRC is not a git checkout (a tarball). Rewritten only when it
# changes. The tools read it at run time from beside themselves (src/io/provenance.cpp), so that a
# new commit changes what new outputs record without changing the tools' bytes (which would
# make every solve run again: Makefile, "install each tool only when its bytes change").
execute_process(COMMAND git -C "${SRC}" describe --always --dirty --tags
                OUTPUT_VARIABLE describe RESULT_VARIABLE rc ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0 OR describe STREQUAL "")
  set(describe "release ${VERSION}")
else()
  set(describe "git ${describe}")
endif()
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL "${describe}\n")
  file(WRITE "${OUT}" "${describe}\n")
endif()
