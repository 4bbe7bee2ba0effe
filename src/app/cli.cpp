#include "sim/time_step.h"
#include "app/cli.h"
#include "observe/preparation_row.h"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <optional>
#include <ostream>

#include "specimen/assembly.h"
#include "engine/dem_world.h"
#include "paper/report_row.h"
#include "paper/reproduce.h"
#include "app/resources.h"
#include "observe/series_row.h"
#include "observe/summary.h"
#include "sim/run.h"
#include "scene/scene_load.h"
#include "studies/study.h"
#include "base/parallel.h"
#include "base/run_error.h"
#include "base/version.h"

namespace porebox {

namespace {

struct Args {
  std::string command, scene, out, scenes, collect, variant;
  bool emit_jobs = false;
  std::vector<std::string> sets;
  bool quiet = false, force = false, quick = false, report_only = false, resume = false;
  int jobs = 0;
  int threads = 0;  // 0: the default (base/parallel.h: default_threads)
  int seeds = 1;  // reproduce: realisations per test
  int grains = 0;  // reproduce: test 1's grains (0: the scenes' own)
  long long checkpoint_every = 0;  // 0: none (run, resume), kBatchCheckpointEvery (study, reproduce)
};

// Returns an error message, or "" when the arguments parse.
std::string parse(const std::vector<std::string>& a, Args& r) {
  if (a.empty()) return "no command given";
  r.command = a[0];
  for (std::size_t i = 1; i < a.size(); ++i) {
    const std::string& s = a[i];
    auto value = [&](const char* opt) -> std::string {
      if (i + 1 >= a.size()) throw std::string(opt) + " needs a value";
      return a[++i];
    };
    if (s == "--out") r.out = value("--out");
    else if (s == "--set") r.sets.push_back(value("--set"));
    else if (s.rfind("--set=", 0) == 0) r.sets.push_back(s.substr(6));
    else if (s.rfind("--out=", 0) == 0) r.out = s.substr(6);
    else if (s == "--quiet") r.quiet = true;
    else if (s == "--force") r.force = true;
    else if (s == "--checkpoint-every" &&
             (r.command == "run" || r.command == "resume" || r.command == "study" || r.command == "reproduce")) {
      const std::string v = value("--checkpoint-every");
      char* end = nullptr;
      const long long n = std::strtoll(v.c_str(), &end, 10);
      if (v.empty() || *end || n < 1)
        throw std::string("--checkpoint-every needs a whole number of steps >= 1, found \"") + v + "\"";
      r.checkpoint_every = n;
    }
    else if (s == "--quick" && r.command == "reproduce") r.quick = true;
    else if (s == "--report-only" && r.command == "reproduce") r.report_only = true;
    else if (s == "--scenes" && r.command == "reproduce") r.scenes = value("--scenes");
    else if (s == "--seeds" && r.command == "reproduce") {
      const std::string v = value("--seeds");
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end || n < 1 || n > kMaxSeeds)
        throw "--seeds needs a whole number in [1, " + std::to_string(kMaxSeeds) + "], found \"" + v + "\"";
      r.seeds = int(n);
    }
    else if (s == "--grains" && r.command == "reproduce") {
      const std::string v = value("--grains");
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end || n < kMinGrains || n > kMaxGrains)
        throw "--grains needs a whole number in [" + std::to_string(kMinGrains) + ", " + std::to_string(kMaxGrains) +
            "], found \"" + v + "\"";
      r.grains = int(n);
    }
    else if (s == "--emit-jobs" && (r.command == "study" || r.command == "reproduce")) r.emit_jobs = true;
    else if (s == "--resume" && (r.command == "study" || r.command == "reproduce")) r.resume = true;
    else if (s == "--collect" && (r.command == "study" || r.command == "reproduce")) r.collect = value("--collect");
    else if (s == "--variant" && r.command == "study") r.variant = value("--variant");
    else if (s == "--jobs" && (r.command == "reproduce" || r.command == "study")) {
      const std::string v = value("--jobs");
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end || n < 1 || n > kMaxThreads)
        throw "--jobs needs a whole number in [1, " + std::to_string(kMaxThreads) + "], found \"" + v + "\"";
      r.jobs = int(n);
    }
    else if (s == "--threads" &&
             (r.command == "run" || r.command == "resume" || r.command == "reproduce" || r.command == "study")) {
      const std::string v = value("--threads");
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end || n < 1 || n > kMaxThreads)
        throw "--threads needs a whole number in [1, " + std::to_string(kMaxThreads) + "], found \"" + v + "\"";
      r.threads = int(n);
    }
    else if (!s.empty() && s[0] == '-') return "unknown option " + s;
    else if (r.scene.empty()) r.scene = s;
    else return "unexpected argument " + s;
  }
  return "";
}


// A verb's refusals as the command line reports them: its message after the verb's
// name, exit 2.
template <class Call>
int refusing(const char* verb, std::ostream& err, Call call) {
  try {
    return call();
  } catch (const SceneError& e) {
    err << verb << ": " << e.what() << "\n";
  } catch (const RunError& e) {
    err << verb << ": " << e.what() << "\n";
  }
  return kExitBadInput;
}

int version_verb(const Args&, std::ostream& out, std::ostream&) {
  out << "porebox " << kVersion << "\nBox2D " << engine_version() << " (" << engine_build()
      << ", sizeof(b2Vec2::x) = " << engine_real_bytes() << ")\n";
  return kExitOk;
}

int keys_verb(const Args&, std::ostream& out, std::ostream&) {
  out << "| key | type | default | unit | allowed | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& k : scene_keys())
    out << "| `" << k.path << "` | " << k.type << " | " << k.default_value << " | " << k.unit << " | " << k.allowed
        << " | " << k.help << " |\n";
  return kExitOk;
}

int outputs_verb(const Args&, std::ostream& out, std::ostream&) {
  out << "### summary.json\n\n| key | type | unit | meaning |\n|---|---|---|---|\n";
  for (const OutputKey& k : summary_keys())
    out << "| `" << k.name << "` | " << k.type << " | " << k.unit << " | " << k.meaning << " |\n";
  out << "\n### series.csv\n\n| column | unit | meaning |\n|---|---|---|\n";
  for (const OutputKey& k : series_keys()) out << "| `" << k.name << "` | " << k.unit << " | " << k.meaning << " |\n";
  out << "\n### preparation.csv\n\n| column | unit | meaning |\n|---|---|---|\n";
  for (const OutputKey& k : PreparationRow::keys()) out << "| `" << k.name << "` | " << k.unit << " | " << k.meaning << " |\n";
  out << "\n### report.json: each test's row (`tests`)\n\nBeside `test`, `name`, `status` and, when the run left one, "
         "`message`; over several realisations each row also has `mean` and `sd` of the summary's keys and `paper` with "
         "the paper's stated values.\n\n| key | unit | meaning |\n|---|---|---|\n";
  for (const OutputKey& k : ReportRow::keys()) out << "| `" << k.name << "` | " << k.unit << " | " << k.meaning << " |\n";
  return kExitOk;
}

int reproduce_verb(const Args& a, std::ostream& out, std::ostream& err) {
  if (!a.scene.empty() || !a.sets.empty()) {
    err << "porebox reproduce: takes no scene and no --set (it runs scenes/paper; see --scenes)\n";
    return kExitBadInput;
  }
  if (!a.collect.empty() && !a.out.empty()) {
    err << "porebox reproduce: --collect DIR builds the report in DIR: no --out with it\n";
    return kExitBadInput;
  }
  ReproduceOptions o;
  o.quick = a.quick;
  o.grains = a.grains;
  o.resume = a.resume;
  o.emit_jobs = a.emit_jobs;
  o.collect = !a.collect.empty();
  o.report_only = a.report_only || o.collect;
  o.out_dir = !a.collect.empty() ? a.collect : !a.out.empty() ? a.out : default_reproduce_dir(a.quick, a.grains);
  if (!a.scenes.empty()) o.scenes_dir = a.scenes;
  o.jobs = a.jobs;
  o.threads = a.threads;
  o.seeds = a.seeds;
  if (a.checkpoint_every > 0) o.checkpoint_every = a.checkpoint_every;
  o.force = a.force;
  o.progress = !a.quiet && isatty(STDERR_FILENO);
  return refusing("porebox reproduce", err, [&] { return reproduce(o, out, err); });
}

int study_verb(const Args& a, std::ostream& out, std::ostream& err) {
  if (a.scene.empty()) {
    err << "porebox study: which study? (porebox study STUDY.json; examples in scenes/studies)\n";
    return kExitBadInput;
  }
  if (!a.sets.empty()) {
    err << "porebox study: takes no --set (a study's settings are in its file: base and each curve's with)\n";
    return kExitBadInput;
  }
  StudyOptions o;
  o.file = a.scene;
  o.out_dir = a.out;
  o.collect_dir = a.collect;
  o.variant = a.variant;
  o.emit_jobs = a.emit_jobs;
  o.force = a.force;
  o.resume = a.resume;
  o.jobs = a.jobs;
  o.threads = a.threads;
  if (a.checkpoint_every > 0) o.checkpoint_every = a.checkpoint_every;
  o.progress = !a.quiet && isatty(STDERR_FILENO);
  return refusing("porebox study", err, [&] { return run_study(o, out, err); });
}

int resume_verb(const Args& a, std::ostream& out, std::ostream& err) {
  if (a.scene.empty()) {
    err << "porebox resume: which run? (porebox resume DIR, DIR as given to run --out)\n";
    return kExitBadInput;
  }
  if (!a.sets.empty() || a.force || !a.out.empty()) {
    err << "porebox resume: takes no --set, --out or --force (the run continues as it was)\n";
    return kExitBadInput;
  }
  RunOptions opt;
  opt.progress = !a.quiet && isatty(STDERR_FILENO);
  opt.checkpoint_every = a.checkpoint_every;
  set_threads(a.threads > 0 ? a.threads : default_threads(1));
  return resume_run(a.scene, opt, out, err);
}

// The scene of `run` and `check`, loaded and checked against the machine; nullopt
// after the message.
std::optional<LoadedScene> load_checked(const Args& a, std::ostream& err) {
  if (a.scene.empty()) {
    err << "porebox " << a.command << ": which scene? (porebox " << a.command << " SCENE.json)\n";
    return std::nullopt;
  }
  try {
    LoadedScene loaded = load_scene_file(a.scene, a.sets);
    check_resources(loaded.scene, a.scene, available_memory());  // refused up front, with the estimate
    return loaded;
  } catch (const SceneError& e) {
    err << "porebox: " << e.what() << "\n";
    return std::nullopt;
  }
}

int check_verb(const Args& a, std::ostream& out, std::ostream& err) {
  const std::optional<LoadedScene> loaded = load_checked(a, err);
  if (!loaded) return kExitBadInput;
  const Scene& scene = loaded->scene;
  try {
    const double dt = choose_time_step(scene, a.scene);  // a scene dt above the stable one is bad input too
    const StableTimeSteps st = stable_time_steps(scene);
    err << "porebox: time step " << dt << " s, limited by "
        << (scene.time.dt > 0 ? "the scene (time.dt)" : st.limited_by(scene.time.safety))
        << " (time.safety " << scene.time.safety << " on the contact springs' step); stable steps: " << st.each()
        << "\n";
  } catch (const SceneError& e) {
    err << "porebox: " << e.what() << "\n";
    return kExitBadInput;
  }
  out << loaded->resolved.dump(2) << "\n";
  return kExitOk;
}

int run_verb(const Args& a, std::ostream& out, std::ostream& err) {
  const std::optional<LoadedScene> loaded = load_checked(a, err);
  if (!loaded) return kExitBadInput;
  RunOptions opt;
  opt.scene_file = a.scene;
  opt.out_dir = a.out.empty() ? "runs/" + loaded->scene.name : a.out;
  opt.force = a.force;
  opt.checkpoint_every = a.checkpoint_every;
  opt.progress = !a.quiet && isatty(STDERR_FILENO);
  set_threads(a.threads > 0 ? a.threads : default_threads(1));
  return run_scene(*loaded, opt, out, err);
}

int help_verb(const Args& a, std::ostream& out, std::ostream& err);

// Every verb once: its synopsis and what it does. The general usage, `porebox help VERB`
// and `porebox VERB --help` are written from this table.
struct Verb {
  const char* name;
  const char* synopsis;  // after "porebox "
  const char* help;      // lines, each indented by the writer
  int (*handle)(const Args&, std::ostream& out, std::ostream& err);
};

const Verb kVerbs[] = {
    {"run", "run SCENE [--out DIR] [--quiet] [--force] [--checkpoint-every N] [--threads N] [--set path=value]...",
     "run a scene; writes DIR/scene.json, DIR/series.csv, DIR/summary.json\n"
     "(DIR defaults to runs/<scene name>); while shearing, a checkpoint every\n"
     "N steps and on SIGINT/SIGTERM (DIR/checkpoint.pbox)\n"
     "--set path=value overrides a scene value (consolidation.sigma3=200e3, or the\n"
     "JSON pointer form /grains/contact/kn=2e8); --force writes into a non-empty DIR;\n"
     "--quiet: no progress line; --threads N: porebox's own phases on N threads\n"
     "(default: the cores, or POREBOX_THREADS); the outputs are the same bits for any N",
     run_verb},
    {"resume", "resume DIR [--quiet] [--checkpoint-every N] [--threads N]",
     "continue a stopped run from DIR/checkpoint.pbox; the outputs equal\n"
     "those of the run had it not stopped",
     resume_verb},
    {"check", "check SCENE [--set path=value]...",
     "validate a scene and print it fully resolved; the time step chosen and the\n"
     "stable step of each mechanism go to stderr",
     check_verb},
    {"reproduce",
     "reproduce [--out DIR] [--jobs N] [--threads N] [--seeds N] [--quick | --grains N] [--scenes DIR] [--quiet] "
     "[--force | --resume] [--checkpoint-every N] [--report-only | --emit-jobs | --collect DIR]",
     "Table 6: prepares the specimens once, runs the nine tests of --scenes DIR\n"
     "(default scenes/paper: the paper's system; scenes/consistent: ours)\n"
     "N at a time (default: the cores), each on --threads threads (default: the\n"
     "cores shared between the jobs), writes comparison plots and\n"
     "DIR/report.md + report.json (DIR defaults to runs/reproduce[_quick|_g<N>]);\n"
     "--quick: 300-grain specimens sheared to 4% (a smoke test);\n"
     "--grains N: test 1 at N grains, the others in proportion, the beads with\n"
     "the perimeter, the pore grid's cells of the scenes' size in grains;\n"
     "--report-only: rebuild plots and report from the runs in DIR;\n"
     "--resume: continue a reproduce stopped in DIR with the same options: the tests\n"
     "that completed are kept, those stopped with a checkpoint resume from it, the\n"
     "rest run; each test checkpoints every --checkpoint-every N steps while\n"
     "shearing (default 100000) and when a signal stops it;\n"
     "--emit-jobs: DIR/jobs.txt, one self-contained command per test (GNU parallel,\n"
     "a Slurm array; with --resume only those still needed), then --collect DIR\n"
     "with the same options writes the report, naming the tests missing;\n"
     "--seeds N: N realisations (seeds s .. s + N - 1, the others in DIR/seed<k>/),\n"
     "the report and plots of their means, each observation decided on them\n"
     "against their standard errors",
     reproduce_verb},
    {"study",
     "study STUDY [--out DIR] [--jobs N] [--threads N] [--quiet] [--force | --resume] [--checkpoint-every N] "
     "[--emit-jobs | --collect DIR | --variant ID]",
     "run a study's variants N at a time (each on --threads threads; default: the\n"
     "cores shared between the jobs) and write DIR/study.csv, study.json and\n"
     "study.png: each variant's error (against the closed form, or its curve's\n"
     "reference run) against its wall time (DIR defaults to runs/study_<name>);\n"
     "--emit-jobs: write DIR/jobs.txt, one self-contained command per variant (GNU\n"
     "parallel, a Slurm array), then --collect DIR builds the outputs from them\n"
     "(naming the variants still missing);\n"
     "--resume: continue a study stopped in DIR (killed, Ctrl-C, lost jobs): the\n"
     "variants whose results stand are kept, the rest run (from their checkpoints:\n"
     "each scene variant checkpoints every --checkpoint-every N steps while\n"
     "shearing, default 100000, and when a signal stops it); with --emit-jobs, only\n"
     "their commands;\n"
     "--variant ID: run one variant (what jobs.txt holds)",
     study_verb},
    {"keys", "keys", "list every scene key with its type, default, unit and meaning (Markdown)", keys_verb},
    {"outputs", "outputs", "list every summary.json key and series.csv column with its unit and meaning (Markdown)",
     outputs_verb},
    {"help", "help [VERB]", "this text, or one verb's (also: porebox VERB --help)", help_verb},
    {"version", "--version", "porebox, Box2D and its precision", version_verb},
};

const char* kExitCodes =
    "exit codes: 0 done, 1 failed, 2 bad input, 3 run stopped as unstable,\n"
    "            130/143 stopped by SIGINT/SIGTERM (resumable when it says so)\n";

std::string indented(const char* text) {
  std::string out = "        ";
  for (const char* c = text; *c; ++c) {
    out += *c;
    if (*c == '\n') out += "        ";
  }
  return out + "\n";
}

std::string usage() {
  std::string u = "usage: porebox <command> [options]\n\ncommands:\n";
  for (const Verb& v : kVerbs) u += std::string("  ") + v.synopsis + "\n" + indented(v.help);
  return u + "\n" + kExitCodes;
}

const Verb* find_verb(const std::string& name) {
  for (const Verb& v : kVerbs)
    if (name == v.name || (std::string(v.name) == "version" && name == "--version")) return &v;
  return nullptr;
}

std::string verb_usage(const Verb& v) {
  return std::string("usage: porebox ") + v.synopsis + "\n\n" + indented(v.help) + "\n" + kExitCodes;
}


int help_verb(const Args& a, std::ostream& out, std::ostream& err) {
  if (a.scene.empty()) {
    out << usage();
    return kExitOk;
  }
  const Verb* v = find_verb(a.scene);
  if (!v) {
    err << "porebox help: no command '" << a.scene << "'\n" << usage();
    return kExitBadInput;
  }
  out << verb_usage(*v);
  return kExitOk;
}

}  // namespace

int cli_main(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err) {
  if (argv.empty() || argv[0] == "--help" || argv[0] == "-h") {
    (argv.empty() ? err : out) << usage();
    return argv.empty() ? kExitBadInput : kExitOk;
  }
  const Verb* v = find_verb(argv[0]);
  if (!v) {
    err << "porebox: unknown command '" << argv[0] << "'\n" << usage();
    return kExitBadInput;
  }
  for (std::size_t i = 1; i < argv.size(); ++i)  // porebox VERB --help (anywhere among its arguments)
    if (argv[i] == "--help" || argv[i] == "-h") {
      out << verb_usage(*v);
      return kExitOk;
    }
  Args a;
  try {
    const std::string bad = parse(argv, a);
    if (!bad.empty()) {
      err << "porebox: " << bad << "\n" << usage();
      return kExitBadInput;
    }
  } catch (const std::string& bad) {
    err << "porebox: " << bad << "\n";
    return kExitBadInput;
  }
  return v->handle(a, out, err);
}

}  // namespace porebox
