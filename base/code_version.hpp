#pragma once
// What built this binary, for every output file and --version: the release and the working
// tree's `git describe` at build time (cmake/write_version.cmake). Only code_version.cpp sees the
// generated header, so a new commit recompiles that one file.
#include <string>

namespace capsflow {

const char* release_version();  // e.g. "0.1.0"
const char* git_revision();     // e.g. "57b2f46b4d00", "...-dirty" with uncommitted changes
std::string code_version();     // release + "+" + revision, as output files record it

}  // namespace capsflow
