#include "reproduce.h"

#include <unistd.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <ostream>
#include <regex>
#include <sstream>
#include <thread>

#include "cli.h"
#include "interrupt.h"
#include "output_files.h"
#include "plot_scripts.h"
#include "report.h"
#include "scene_load.h"
#include "subprocess.h"

namespace porebox {

namespace fs = std::filesystem;

namespace {

constexpr int kQuickGrains = 300;      // of 1228
constexpr int kQuickBeads = 150;       // 300 x sqrt(300 / 1228), so beads keep their size
constexpr double kQuickStrain = 0.04;  // shear end, -

struct Job {
  int number = 0;
  std::string name, scene_file, specimen;
  std::vector<std::string> sets;  // --set for its run
  bool has_frames = false;
  double end_strain = 0.1;
  int pid = -1;
  int code = -1;
  double fraction = 0;
  double last_step = 0, last_poll = -1, rate = 0;  // steps/s between progress polls
};

// Step (1st column) and axial strain (3rd) of the last complete line of a growing series.csv.
std::pair<double, double> last_row(const std::string& csv) {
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

std::string clock(double s) {
  std::ostringstream o;
  const long t = std::lround(std::max(0.0, s));
  o << t / 60 << "m" << std::setw(2) << std::setfill('0') << t % 60 << "s";
  return o.str();
}

// Runs jobs N at a time; `argv_of` gives each its command. Returns false if interrupted.
template <class ArgvOf, class Fraction>
bool run_all(std::vector<Job*>& jobs, int parallel, const std::string& stage, const std::string& logs, ArgvOf argv_of,
             Fraction fraction_of, const ReproduceOptions& opt, std::ostream& out, std::ostream& err) {
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t next = 0, done = 0;
  std::vector<Job*> running;
  auto now = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  double last_draw = -1;
  while (done < jobs.size()) {
    if (pending_signal()) {
      for (Job* j : running) ::kill(j->pid, SIGTERM);
      for (Job* j : running) j->code = wait_child(j->pid);
      if (opt.progress) err << "\n";
      return false;
    }
    while (running.size() < std::size_t(parallel) && next < jobs.size()) {
      Job* j = jobs[next++];
      j->pid = spawn(argv_of(*j), "", logs + "/" + j->name + "." + stage + ".log");
      running.push_back(j);
      if (!opt.progress) out << "porebox reproduce: " << stage << " " << j->name << " started\n" << std::flush;
    }
    // Reap whoever finished.
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      const pid_t r = ::waitpid((*it)->pid, &status, WNOHANG);
      if (r == (*it)->pid) {
        (*it)->code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        (*it)->fraction = 1;
        ++done;
        if (opt.progress) err << "\r\033[K";
        out << "porebox reproduce: " << stage << " " << (*it)->name
            << ((*it)->code == 0 ? " done" : " FAILED (exit " + std::to_string((*it)->code) + ", see " + logs + "/" +
                                                 (*it)->name + "." + stage + ".log)")
            << " [" << clock(now()) << "]\n"
            << std::flush;
        it = running.erase(it);
      } else {
        ++it;
      }
    }
    if (opt.progress && now() - last_draw >= 1.0) {
      last_draw = now();
      double total = double(done);
      std::ostringstream line;
      line << "\r\033[K[" << stage << " " << done << "/" << jobs.size() << "]";
      for (Job* j : running) {
        const auto [step, fraction] = fraction_of(*j);
        if (!std::isfinite(fraction)) {  // preparation: no measure of how far it is
          line << " " << j->name.substr(0, j->name.find('_'));
          continue;
        }
        j->fraction = std::clamp(fraction, 0.0, 1.0);
        if (j->last_poll >= 0 && step > j->last_step) j->rate = (step - j->last_step) / (now() - j->last_poll);
        j->last_step = step;
        j->last_poll = now();
        total += j->fraction;
        line << " " << j->name.substr(0, j->name.find('_')) << " " << std::fixed << std::setprecision(0)
             << 100 * j->fraction << "%";
        if (j->rate > 0) line << " " << std::setprecision(0) << j->rate << " steps/s";
      }
      const double frac = total / double(jobs.size());
      line << " | " << clock(now());
      if (frac > 0.02 && frac < 1) line << " | ETA " << clock(now() * (1 - frac) / frac);
      err << line.str() << std::flush;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return true;
}

}  // namespace

int reproduce(const ReproduceOptions& opt, std::ostream& out, std::ostream& err) {
  const auto t0 = std::chrono::steady_clock::now();
  // 1. The nine scenes.
  std::vector<Job> jobs;
  std::error_code ec;
  if (!fs::is_directory(opt.scenes_dir, ec)) {
    err << "porebox reproduce: no scene directory " << opt.scenes_dir
        << " (run from the porebox source tree, or give --scenes DIR with test1_*.json ... test9_*.json)\n";
    return kExitBadInput;
  }
  const std::regex name_re("test([1-9])_.*\\.json");
  for (const auto& entry : fs::directory_iterator(opt.scenes_dir)) {
    std::smatch m;
    const std::string file = entry.path().filename().string();
    if (!std::regex_match(file, m, name_re)) continue;
    Job j;
    j.number = std::stoi(m[1]);
    j.scene_file = entry.path().string();
    jobs.push_back(j);
  }
  std::sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) { return a.number < b.number; });
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (int(i) + 1 != jobs[i].number || (i + 1 < jobs.size() && jobs[i + 1].number == jobs[i].number)) {
      err << "porebox reproduce: " << opt.scenes_dir << " must hold exactly one test<N>_*.json for N = 1..9\n";
      return kExitBadInput;
    }
  if (jobs.size() != 9) {
    err << "porebox reproduce: " << opt.scenes_dir << " holds " << jobs.size() << " of the nine test<N>_*.json scenes\n";
    return kExitBadInput;
  }
  const std::string dir = opt.out_dir;
  const std::string bad_dir = opt.report_only ? (fs::is_directory(dir, ec) ? "" : dir + " does not exist (nothing to report)")
                                              : prepare_output_dir(dir, opt.force);
  if (!bad_dir.empty()) {
    err << "porebox reproduce: --out " << bad_dir << " (specimens prepared there are reused with --force)\n";
    return kExitBadInput;
  }
  const std::string logs = dir + "/logs", specimens = dir + "/specimens";
  fs::create_directories(logs);
  fs::create_directories(specimens);
  for (Job& j : jobs) {
    try {
      const LoadedScene base = load_scene_file(j.scene_file, {});
      const Scene& s = base.scene;
      j.name = s.name;
      j.has_frames = bool(s.frames);
      j.end_strain = s.shear ? s.shear->axial_strain_end : 0.1;
      const std::string spec = fs::path(s.specimen.file.empty() ? s.name + ".specimen" : s.specimen.file).filename().string();
      j.specimen = specimens + "/" + (opt.quick ? "quick_" : "") + spec;
      j.sets = {"specimen.file=" + j.specimen};
      if (opt.quick) {
        j.end_strain = std::min(j.end_strain, kQuickStrain);
        const int grains = std::max(50, int(std::lround(s.grains.count * double(kQuickGrains) / 1228.0)));
        j.sets.push_back("grains.count=" + std::to_string(grains));
        j.sets.push_back("membrane.beads=" + std::to_string(kQuickBeads));
        j.sets.push_back("shear.axial_strain_end=" + format_number(j.end_strain));
        j.sets.push_back("output.fabric_strains=[0,0.01," + format_number(j.end_strain) + "]");
        if (j.has_frames) j.sets.push_back("frames.at_strains=[" + format_number(j.end_strain) + "]");
      }
      load_scene_file(j.scene_file, j.sets);  // the variant must be valid too
    } catch (const SceneError& e) {
      err << "porebox reproduce: " << e.what() << "\n";
      return kExitBadInput;
    }
  }
  const int parallel = opt.jobs > 0 ? opt.jobs : std::max(1u, std::thread::hardware_concurrency());
  install_interrupt_handlers();
  const std::string self = self_executable();
  out << "porebox reproduce: " << (opt.quick ? "quick" : "full-scale") << " Table 6 into " << dir << ", " << parallel
      << " at a time\n";

  // 2. One preparation per distinct specimen file: the first test naming it, without shear.
  std::map<std::string, Job*> first_of;
  std::vector<Job*> prep;
  for (Job& j : jobs)
    if (!first_of.count(j.specimen)) {
      first_of[j.specimen] = &j;
      prep.push_back(&j);
    }
  auto prep_argv = [&](const Job& j) {
    std::vector<std::string> a{self, "run", j.scene_file, "--out", dir + "/prepare/" + j.name, "--force", "--quiet"};
    for (const auto& s : j.sets) a.insert(a.end(), {"--set", s});
    a.insert(a.end(), {"--set", "shear=null", "--set", "fluid=null", "--set", "frames=null"});
    return a;
  };
  bool finished = opt.report_only || run_all(prep, parallel, "prepare", logs, prep_argv,
                                             [](const Job&) { return std::pair<double, double>(0, NAN); }, opt, out, err);
  if (opt.report_only)
    for (Job& j : jobs) j.code = 0;
  std::vector<Job*> runs;
  for (Job& j : jobs)
    if (first_of[j.specimen]->code == 0) runs.push_back(&j);
    else j.code = first_of[j.specimen]->code;

  // 3. The tests.
  auto run_argv = [&](const Job& j) {
    std::vector<std::string> a{self, "run", j.scene_file, "--out", dir + "/" + j.name, "--force", "--quiet"};
    for (const auto& s : j.sets) a.insert(a.end(), {"--set", s});
    return a;
  };
  auto fraction = [&](const Job& j) {
    const auto r = last_row(dir + "/" + j.name + "/series.csv");
    return std::pair<double, double>(r.first, r.second / j.end_strain);
  };
  if (finished && !opt.report_only) finished = run_all(runs, parallel, "run", logs, run_argv, fraction, opt, out, err);

  // 4. Comparisons and the report.
  std::vector<TestResult> results;
  for (const Job& j : jobs) {
    TestResult t;
    t.number = j.number;
    t.name = j.name;
    const std::string sum = dir + "/" + j.name + "/summary.json";
    std::ifstream in(sum);
    if (in) {
      try {
        t.summary = json::parse(in);
        t.status = t.summary.value("status", std::string("unknown"));
      } catch (const std::exception&) {
        t.status = "unreadable summary.json";
      }
    } else {
      t.status = j.code < 0 ? "not run" : "failed before its summary (exit " + std::to_string(j.code) + ")";
    }
    t.series = read_series(dir + "/" + j.name + "/series.csv");
    results.push_back(std::move(t));
  }
  fs::create_directories(dir + "/plots");
  auto csv = [&](int n) { return "../" + jobs[std::size_t(n - 1)].name + "/series.csv"; };
  auto label = [&](int n, const std::string& what) { return "test " + std::to_string(n) + " (" + what + ")"; };
  struct Figure {
    std::string file, title;
    std::vector<CompareSeries> series;
  };
  const std::vector<Figure> figures = {
      {"compare_1_9", "Tests 1 and 9: undrained (coupled) vs drained", {{label(1, "undrained, coupled"), csv(1)}, {label(9, "drained"), csv(9)}}},
      {"compare_1_2_3", "Tests 1, 2, 3: initial void ratio", {{label(1, "densest"), csv(1)}, {label(2, "looser"), csv(2)}, {label(3, "loosest"), csv(3)}}},
      {"compare_1_4_5", "Tests 1, 4, 5: confining stress sigma3", {{label(1, "100 kPa"), csv(1)}, {label(4, "200 kPa"), csv(4)}, {label(5, "300 kPa"), csv(5)}}},
      {"compare_1_6_7", "Tests 6, 1, 7: interparticle friction mu", {{label(6, "mu 0.4"), csv(6)}, {label(1, "mu 0.5"), csv(1)}, {label(7, "mu 0.6"), csv(7)}}},
      {"compare_1_8", "Tests 1 and 8: coupled vs constant volume", {{label(1, "coupled"), csv(1)}, {label(8, "constant volume"), csv(8)}}}};
  std::string plot_note;
  for (Figure f : figures) {
    // Only the tests that wrote a series (a failed or unfinished test is left out).
    f.series.erase(std::remove_if(f.series.begin(), f.series.end(),
                                  [&](const CompareSeries& c) { return !fs::exists(dir + "/plots/" + c.csv); }),
                   f.series.end());
    if (f.series.size() < 2) continue;
    const std::string note =
        write_and_plot(dir + "/plots", f.file + ".gp", compare_script(f.title, f.file + ".png", f.series));
    if (!note.empty() && plot_note.empty()) plot_note = note;
  }
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (opt.report_only) {  // the wall time is the runs', from the report being rebuilt
    std::ifstream old(dir + "/report.json");
    try {
      wall = old ? json::parse(old).value("wall_time_s", NAN) : NAN;
    } catch (const std::exception&) {
      wall = NAN;
    }
  }
  json report = report_json(results, wall, opt.quick);
  report["parallel_jobs"] = parallel;
  report["interrupted"] = !finished;
  write_file_atomic(dir + "/report.json", report.dump(2) + "\n");
  write_file_atomic(dir + "/report.md", report_markdown(report));
  if (!plot_note.empty()) out << "porebox reproduce: " << plot_note << "\n";
  int failed = 0;
  for (const TestResult& t : results) failed += t.status != "completed";
  out << "porebox reproduce: " << (9 - failed) << " of 9 tests completed; "
      << report["observations_reproduced"].get<int>() << " of " << report["observations_evaluated"].get<int>()
      << " observations reproduced; " << std::fixed << std::setprecision(0) << wall << " s; report in " << dir
      << "/report.md\n";
  if (!finished) {
    err << "porebox reproduce: interrupted; the report covers what finished (run again with --force to redo; "
           "prepared specimens are reused)\n";
    return 128 + pending_signal();
  }
  return failed ? kExitFailed : kExitOk;
}

}  // namespace porebox
