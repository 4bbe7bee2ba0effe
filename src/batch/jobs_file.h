#pragma once
// A batch beyond one machine: DIR/jobs.txt, one self-contained shell command per job
// (`cd CWD && porebox ...`), for GNU parallel or a Slurm array, and what to tell the
// user about running them and collecting what they wrote.
#include <iosfwd>
#include <string>
#include <vector>

namespace porebox {

struct JobsFile {
  std::string tool;      // the event lines' prefix: "porebox study"
  std::string dir;       // where jobs.txt goes, as the user named it
  std::string per;       // what each line is: "variant", "test"
  std::string then;      // the line after the advice: how to collect the outputs
};

// Writes dir/jobs.txt (atomically) from the commands, each run from `cwd`, and prints
// how to run them here or as a Slurm array.
void write_jobs_file(const JobsFile& f, const std::string& cwd, const std::vector<std::vector<std::string>>& commands,
                     std::ostream& out);

}  // namespace porebox
