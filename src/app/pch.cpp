// Empty: the precompiled headers of the command line and the tools are built with it (CMakeLists.txt, fibnet_pch).
