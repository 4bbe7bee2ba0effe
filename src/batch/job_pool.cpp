#include "batch/job_pool.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>
#include <thread>

#include "base/interrupt.h"
#include "base/parallel.h"
#include "base/run_error.h"
#include "base/subprocess.h"

namespace porebox {

std::pair<double, double> last_series_row(const std::string& csv) {
  std::ifstream in(csv, std::ios::binary);
  if (!in) return {0, 0};
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff back = std::min<std::streamoff>(size, 4096);
  in.seekg(size - back);
  std::string tail(std::size_t(back), '\0');
  in.read(&tail[0], back);
  const auto end = tail.rfind('\n');
  if (end == std::string::npos || end == 0) return {0, 0};
  const auto start = tail.rfind('\n', end - 1);
  const std::size_t from = start == std::string::npos ? 0 : start + 1;
  std::stringstream ls(tail.substr(from, end - from));
  std::string v[3];
  for (int i = 0; i < 3 && std::getline(ls, v[i], ','); ++i) {
  }
  const double step = std::strtod(v[0].c_str(), nullptr), strain = std::strtod(v[2].c_str(), nullptr);
  return {std::isfinite(step) ? step : 0, std::isfinite(strain) ? strain : 0};
}

std::string clock_text(double s) {
  std::ostringstream o;
  const long t = std::lround(std::max(0.0, s));
  o << t / 60 << "m" << std::setw(2) << std::setfill('0') << t % 60 << "s";
  return o.str();
}

bool run_pool(std::vector<PoolJob*>& jobs, int parallel, const PoolOptions& opt, std::ostream& out, std::ostream& err) {
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t next = 0, done = 0;
  std::vector<PoolJob*> running;
  auto now = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  auto log_of = [&](const PoolJob& j) { return opt.logs + "/" + j.name + "." + opt.stage + ".log"; };
  double last_draw = -1;
  while (done < jobs.size()) {
    if (pending_signal()) {
      for (PoolJob* j : running) ::kill(j->pid, SIGTERM);
      for (PoolJob* j : running) j->code = wait_child(j->pid);
      if (opt.progress) err << "\n";
      return false;
    }
    while (running.size() < std::size_t(std::max(1, parallel)) && next < jobs.size()) {
      PoolJob* j = jobs[next++];
      std::vector<std::string> argv = j->argv;
      if (opt.threads > 0) argv.insert(argv.end(), {"--threads", std::to_string(opt.threads)});
      j->pid = spawn(argv, "", log_of(*j));
      running.push_back(j);
      if (!opt.progress) out << opt.tool << ": " << opt.stage << " " << j->name << " started\n" << std::flush;
    }
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      const pid_t r = ::waitpid((*it)->pid, &status, WNOHANG);
      if (r != (*it)->pid) {
        ++it;
        continue;
      }
      PoolJob& j = **it;
      j.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      j.fraction = 1;
      ++done;
      if (opt.progress) err << "\r\033[K";
      out << opt.tool << ": " << opt.stage << " " << j.name
          << (j.code == 0 ? " done" : " FAILED (exit " + std::to_string(j.code) + ", see " + log_of(j) + ")") << " ["
          << clock_text(now()) << "]\n"
          << std::flush;
      it = running.erase(it);
    }
    if (opt.progress && now() - last_draw >= 1.0) {
      last_draw = now();
      double total = double(done);
      std::ostringstream line;
      line << "\r\033[K[" << opt.stage << " " << done << "/" << jobs.size() << "]";
      for (PoolJob* j : running) {
        const std::string& label = j->label.empty() ? j->name : j->label;
        if (j->series_csv.empty() || !(j->end_strain > 0)) {  // no measure of how far it is
          line << " " << label;
          continue;
        }
        const auto [step, strain] = last_series_row(j->series_csv);
        j->fraction = std::clamp(strain / j->end_strain, 0.0, 1.0);
        if (j->last_poll >= 0 && step > j->last_step) j->rate = (step - j->last_step) / (now() - j->last_poll);
        j->last_step = step;
        j->last_poll = now();
        total += j->fraction;
        line << " " << label << " " << std::fixed << std::setprecision(0) << 100 * j->fraction << "%";
        if (j->rate > 0) line << " " << std::setprecision(0) << j->rate << " steps/s";
      }
      const double frac = total / double(jobs.size());
      line << " | " << clock_text(now());
      if (frac > 0.02 && frac < 1) line << " | ETA " << clock_text(now() * (1 - frac) / frac);
      err << line.str() << std::flush;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return true;
}

void check_batch_counts(int jobs, int threads, long long checkpoint_every) {
  auto count = [](const char* what, int n) {
    if (n < 0 || n > kMaxThreads)
      throw RunError(std::string(what) + " 0 (the default) or in [1, " + std::to_string(kMaxThreads) + "], not " +
                     std::to_string(n));
  };
  count("jobs", jobs);
  count("threads", threads);
  if (checkpoint_every < 1)
    throw RunError("checkpoint_every a whole number of steps >= 1, not " + std::to_string(checkpoint_every));
}

}  // namespace porebox
