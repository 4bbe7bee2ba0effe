#pragma once
// The `porebox` command line: subcommands, help, exit codes.
//   0 done, 1 failed (I/O, internal), 2 bad input (scene, arguments), 3 run unstable,
//   130 / 143 interrupted by SIGINT / SIGTERM (outputs so far kept).
#include <iosfwd>
#include <string>
#include <vector>

#include "base/exit_code.h"

namespace porebox {


int cli_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace porebox
