// porebox's C++ side for Python (the `porebox` package, python/porebox/__init__.py):
// scenes resolved and runs made by the same functions the command line calls, so a run
// through Python writes the same files. Text in, text out: the package turns JSON into
// dicts and the series into numpy arrays.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <csignal>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.h"
#include "app/resources.h"
#include "base/subprocess.h"
#include "base/exit_code.h"
#include "base/version.h"
#include "paper/reproduce.h"
#include "scene/scene_load.h"
#include "sim/run.h"
#include "studies/study.h"
#include "signals_kept.h"
#include "simulation.h"

namespace py = pybind11;
using namespace porebox;

namespace {

// The resolved scene as scene.json has it (defaults, overrides, provenance), as text.
std::string resolve(const std::string& text, const std::string& file, const std::vector<std::string>& overrides) {
  return scene_record(load_scene_text(text, file, overrides)).dump();
}

// Runs the scene into out_dir as `porebox run` does; returns (exit code, what it said on
// stdout, on stderr). The GIL is released while it runs.
py::tuple run(const std::string& text, const std::string& file, const std::vector<std::string>& overrides,
              const std::string& out_dir, bool force, bool progress) {
  const LoadedScene scene = load_scene_text(text, file, overrides);
  check_resources(scene.scene, file, available_memory());  // refused up front, as porebox run does
  RunOptions opt;
  opt.scene_file = file;
  opt.out_dir = out_dir;
  opt.force = force;
  opt.progress = progress;
  std::ostringstream out, err;
  int code = 0;
  {
    py::gil_scoped_release free;
    SignalsKept kept;
    std::ostream& messages = progress ? static_cast<std::ostream&>(std::cerr) : err;  // progress on the terminal
    code = run_scene(scene, opt, out, messages);
  }
  return py::make_tuple(code, out.str(), err.str());
}

// Continues the stopped run in dir from its checkpoint, as `porebox resume` does; returns
// (exit code, stdout, stderr).
py::tuple resume(const std::string& dir, bool progress) {
  RunOptions opt;
  opt.progress = progress;
  std::ostringstream out, err;
  int code = 0;
  {
    py::gil_scoped_release free;
    SignalsKept kept;
    std::ostream& messages = progress ? static_cast<std::ostream&>(std::cerr) : err;
    code = resume_run(dir, opt, out, messages);
  }
  return py::make_tuple(code, out.str(), err.str());
}

// Runs `call(out, err)` as the command line runs a verb: the GIL released, porebox's
// signal handlers in place; returns (exit code, stdout, stderr).
template <class Verb>
py::tuple as_verb(bool progress, Verb call) {
  std::ostringstream out, err;
  int code = 0;
  {
    py::gil_scoped_release free;
    SignalsKept kept;
    std::ostream& messages = progress ? static_cast<std::ostream&>(std::cerr) : err;
    code = call(out, messages);
  }
  return py::make_tuple(code, out.str(), err.str());
}

// A verb of the command line (reproduce, study) with its arguments, as `porebox ARGS`
// runs it: the same parsing, defaults and refusals. Returns (exit code, stdout, stderr).
py::tuple verb(const std::vector<std::string>& args, bool progress) {
  return as_verb(progress, [&](std::ostream& out, std::ostream& err) { return cli_main(args, out, err); });
}

}  // namespace

PYBIND11_MODULE(_porebox, m) {
  m.doc() = "porebox's C++ side; use the porebox package";
  m.attr("__version__") = kVersion;
  // The exit codes the package reads (base/exit_code.h): bad input, and stopped by SIGINT or SIGTERM.
  m.attr("EXIT_BAD_INPUT") = int(kExitBadInput);
  m.attr("EXIT_INTERRUPTED") = py::make_tuple(interrupted_exit_code(SIGINT), interrupted_exit_code(SIGTERM));
  py::register_exception<SceneError>(m, "SceneError", PyExc_ValueError);
  m.def("resolve", &resolve, py::arg("text"), py::arg("file"), py::arg("overrides"));
  m.def("resume", &resume, py::arg("dir"), py::arg("progress"));
  m.def("run", &run, py::arg("text"), py::arg("file"), py::arg("overrides"), py::arg("out_dir"), py::arg("force"),
        py::arg("progress"));
  m.def("verb", &verb, py::arg("args"), py::arg("progress"));
  // The verbs' default output directories, as the command line picks them.
  m.def("study_dir", [](const std::string& file) { return default_study_dir(load_study(file)); }, py::arg("file"));
  m.def("reproduce_dir", &default_reproduce_dir, py::arg("quick"), py::arg("grains"));
  // The command line that study and reproduce start for each test (this process is python3).
  m.def("set_binary", &set_self_executable, py::arg("path"));
  m.attr("built_binary") = POREBOX_BINARY_PATH;
  bind_simulation(m);
}
