#pragma once
// A TempDirTest whose runs go to named folders inside it, without progress lines.
#include <string>

#include "run/simulation.hpp"
#include "tests/support/temp_dir.hpp"

namespace capsflow {

class RunFolderTest : public TempDirTest {
 protected:
  RunOptions options(const std::string& name) const {
    RunOptions o;
    o.out_dir = dir_ / name;
    o.progress = false;
    return o;
  }
};

}  // namespace capsflow
