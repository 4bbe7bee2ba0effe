#include "batch/jobs_file.h"

#include <algorithm>
#include <filesystem>
#include <ostream>
#include <sstream>
#include <thread>

#include "base/output_files.h"
#include "base/subprocess.h"

namespace porebox {

void write_jobs_file(const JobsFile& f, const std::string& cwd, const std::vector<std::vector<std::string>>& commands,
                     std::ostream& out) {
  std::ostringstream lines;
  for (const std::vector<std::string>& argv : commands) {
    lines << "cd " << shell_quoted(cwd) << " &&";
    for (const std::string& a : argv) lines << " " << shell_quoted(a);
    lines << "\n";
  }
  write_file_atomic(f.dir + "/jobs.txt", lines.str());
  if (commands.empty()) {
    out << f.tool << ": nothing left to run in " << f.dir << " (jobs.txt is empty)\n" << f.then << "\n";
    return;
  }
  out << f.tool << ": " << commands.size() << " commands in " << f.dir << "/jobs.txt, one per " << f.per
      << ". Run them with\n"
      << "  parallel --jobs " << std::max(1u, std::thread::hardware_concurrency()) << " < " << f.dir << "/jobs.txt\n"
      << "or as a Slurm array (sbatch --array=1-" << commands.size() << "), each task running\n"
      << "  sed -n \"${SLURM_ARRAY_TASK_ID}p\" " << std::filesystem::absolute(f.dir).string() << "/jobs.txt | sh\n"
      << f.then << "\n";
}

}  // namespace porebox
