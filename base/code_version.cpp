#include "base/code_version.hpp"

#include "capsflow_version.hpp"

namespace capsflow {

const char* release_version() { return kVersion; }
const char* git_revision() { return kGitSha; }
std::string code_version() { return std::string(kVersion) + "+" + kGitSha; }

}  // namespace capsflow
