// porebox's C++ side for Python (the `porebox` package, python/porebox/): scenes
// resolved and runs, studies and reproduce made by the same functions the command line
// calls, with its option structs and exception types (SceneError, RunError), so a run
// through Python writes the same files. The package turns JSON into dicts and the
// series into numpy arrays.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <csignal>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "app/resources.h"
#include "base/subprocess.h"
#include "base/exit_code.h"
#include "base/run_error.h"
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

// porebox study with its options: (exit code, stdout, stderr); refusals raise SceneError
// or RunError with the command line's messages.
py::tuple study(const StudyOptions& o) {
  return as_verb(o.progress, [&](std::ostream& out, std::ostream& err) { return run_study(o, out, err); });
}

// porebox reproduce with its options, as study().
py::tuple reproduce_table(const ReproduceOptions& o) {
  return as_verb(o.progress, [&](std::ostream& out, std::ostream& err) { return reproduce(o, out, err); });
}

// The verbs' option structs, field by field as their headers document them.
void bind_options(py::module_& m) {
  py::class_<StudyOptions>(m, "StudyOptions")
      .def(py::init<>())
      .def_readwrite("file", &StudyOptions::file)
      .def_readwrite("out_dir", &StudyOptions::out_dir)
      .def_readwrite("variant", &StudyOptions::variant)
      .def_readwrite("collect_dir", &StudyOptions::collect_dir)
      .def_readwrite("emit_jobs", &StudyOptions::emit_jobs)
      .def_readwrite("force", &StudyOptions::force)
      .def_readwrite("resume", &StudyOptions::resume)
      .def_readwrite("jobs", &StudyOptions::jobs)
      .def_readwrite("threads", &StudyOptions::threads)
      .def_readwrite("checkpoint_every", &StudyOptions::checkpoint_every)
      .def_readwrite("progress", &StudyOptions::progress);
  py::class_<ReproduceOptions>(m, "ReproduceOptions")
      .def(py::init<>())
      .def_readwrite("out_dir", &ReproduceOptions::out_dir)
      .def_readwrite("scenes_dir", &ReproduceOptions::scenes_dir)
      .def_readwrite("report_only", &ReproduceOptions::report_only)
      .def_readwrite("jobs", &ReproduceOptions::jobs)
      .def_readwrite("threads", &ReproduceOptions::threads)
      .def_readwrite("quick", &ReproduceOptions::quick)
      .def_readwrite("force", &ReproduceOptions::force)
      .def_readwrite("progress", &ReproduceOptions::progress)
      .def_readwrite("seeds", &ReproduceOptions::seeds)
      .def_readwrite("checkpoint_every", &ReproduceOptions::checkpoint_every)
      .def_readwrite("grains", &ReproduceOptions::grains)
      .def_readwrite("resume", &ReproduceOptions::resume)
      .def_readwrite("emit_jobs", &ReproduceOptions::emit_jobs)
      .def_readwrite("collect", &ReproduceOptions::collect);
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
  py::register_exception<RunError>(m, "RunError", PyExc_RuntimeError);
  bind_options(m);
  m.def("study", &study, py::arg("options"));
  m.def("reproduce", &reproduce_table, py::arg("options"));
  // The verbs' default output directories, as the command line picks them.
  m.def("study_dir", [](const std::string& file) { return default_study_dir(load_study(file)); }, py::arg("file"));
  m.def("reproduce_dir", &default_reproduce_dir, py::arg("quick"), py::arg("grains"));
  // The command line that study and reproduce start for each test (this process is python3).
  m.def("set_binary", &set_self_executable, py::arg("path"));
  m.attr("built_binary") = POREBOX_BINARY_PATH;
  bind_simulation(m);
}
