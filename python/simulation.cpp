// porebox.Simulation's C++ side: a LiveRun (sim/live_run.h) and what Python reads of the
// step it waits at, as numpy arrays. Every array is a copy made when asked: nothing the
// caller does to one reaches the run.
#include "simulation.h"

#include "signals_kept.h"

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <exception>
#include <memory>
#include <stdexcept>

#include "engine/dem_world.h"
#include "fluid/pore_fluid.h"
#include "scene/scene_load.h"
#include "sim/live_run.h"
#include "sim/part.h"

namespace py = pybind11;

namespace porebox {

namespace {

py::array_t<double> vector_of(const std::vector<double>& v) {
  py::array_t<double> a(py::ssize_t(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// n x 2 from pairs.
py::array_t<double> pairs_of(const std::vector<double>& xy) {
  py::array_t<double> a({py::ssize_t(xy.size() / 2), py::ssize_t(2)});
  std::copy(xy.begin(), xy.end(), a.mutable_data());
  return a;
}

template <class T>
py::array_t<T> ints_of(const std::vector<T>& v) {
  py::array_t<T> a(py::ssize_t(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// ny x nx, row-major from the bottom.
py::array_t<double> grid_of(const std::vector<double>& v, int nx, int ny) {
  py::array_t<double> a({py::ssize_t(ny), py::ssize_t(nx)});
  std::copy(v.begin(), v.begin() + std::ptrdiff_t(nx) * ny, a.mutable_data());
  return a;
}

// Named arrays as a dict, in the order given.
py::dict arrays(std::initializer_list<std::pair<const char*, py::object>> columns) {
  py::dict d;
  for (const auto& [name, values] : columns) d[name] = values;
  return d;
}

class Simulation {
 public:
  Simulation(const std::string& text, const std::string& file, const std::vector<std::string>& overrides,
             const std::string& out_dir, bool force, bool progress) {
    RunOptions opt;
    opt.scene_file = file;
    opt.out_dir = out_dir;
    opt.force = force;
    opt.progress = progress;
    run_ = std::make_unique<LiveRun>(load_scene_text(text, file, overrides), opt);
  }

  ~Simulation() {
    py::gil_scoped_release free;  // a callback due before the run ends needs it
    run_.reset();
  }

  // `callback(stage_step)` (the package's dispatcher) at the multiples of `every`.
  void set_callback(std::vector<long long> every, py::function callback) {
    for (long long e : every)
      if (e <= 0) throw py::value_error("every: a number of steps > 0, not " + std::to_string(e));
    callback_ = callback;
    run_->set_callback(std::move(every), [this](const StepView& v) { return call_back(v); });
  }

  // "steps", "next_stage" or "end"; true when the run waits at a step.
  bool advance(const std::string& until, long long n) {
    const LiveRun::Until u = until == "steps"        ? LiveRun::Until::steps
                             : until == "next_stage" ? LiveRun::Until::next_stage
                                                     : LiveRun::Until::end;
    bool waiting = false;
    {
      py::gil_scoped_release free;
      SignalsKept kept;
      waiting = run_->advance(u, n);
    }
    if (failure_) {  // a callback's exception, raised here as itself
      std::exception_ptr e = failure_;
      failure_ = nullptr;
      std::rethrow_exception(e);
    }
    return waiting;
  }

  void close() {
    py::gil_scoped_release free;
    run_->close();
  }

  bool started() const { return run_->started(); }
  bool finished() const { return run_->finished(); }
  bool at_step() const { return run_->view() != nullptr; }
  int exit_code() const { return run_->exit_code(); }
  std::string said() const { return run_->said(); }
  std::string errors() const { return run_->errors(); }

  py::dict where() const {
    const StepView& v = view();
    py::dict d;
    d["stage"] = v.stage;
    d["stage_index"] = v.id.stage_index;
    d["stage_step"] = v.id.stage_step;
    d["run_step"] = v.id.run_step;
    d["time"] = v.ctx->a.time;
    d["dt"] = v.ctx->a.dt;
    return d;
  }

  py::dict measures() const {
    py::dict d;
    for (const auto& [name, value] : view().measures()) d[py::str(name)] = value;
    return d;
  }

  py::dict bodies() const {
    const DemWorld& w = *view().ctx->a.world;
    std::vector<std::int64_t> id;
    std::vector<std::string> kind;
    std::vector<double> radius, mass, position, velocity, spin, force, torque;
    for (int b = 0; b < w.size(); ++b) {
      if (!w.alive(b)) continue;
      id.push_back(b);
      kind.emplace_back(kind_name(w.kind(b)));
      radius.push_back(w.kind(b) == Kind::wall ? 0.0 : w.radius(b));
      mass.push_back(w.kind(b) == Kind::wall ? 0.0 : w.mass(b));
      position.insert(position.end(), {w.position(b).x, w.position(b).y});
      velocity.insert(velocity.end(), {w.velocity(b).x, w.velocity(b).y});
      force.insert(force.end(), {w.force_x(b), w.force_y(b)});
      spin.push_back(w.spin(b));
      torque.push_back(w.torque(b));
    }
    return arrays({{"id", ints_of(id)},
                   {"kind", py::array(py::cast(kind))},
                   {"radius", vector_of(radius)},
                   {"mass", vector_of(mass)},
                   {"position", pairs_of(position)},
                   {"velocity", pairs_of(velocity)},
                   {"angular_velocity", vector_of(spin)},
                   {"force", pairs_of(force)},
                   {"torque", vector_of(torque)}});
  }

  py::dict contacts() const {
    const DemWorld& w = *view().ctx->a.world;
    if (!w.recorded()) throw std::logic_error("porebox: this step made no contact records");
    std::vector<std::int64_t> a, b;
    std::vector<double> normal, point, fn, fs, overlap;
    std::vector<bool> sliding;
    for (const ContactRecord& c : w.contacts_in_pair_order()) {
      a.push_back(c.a);
      b.push_back(c.b);
      normal.insert(normal.end(), {c.nx, c.ny});
      point.insert(point.end(), {c.cx, c.cy});
      fn.push_back(c.fn);
      fs.push_back(c.fs);
      overlap.push_back(c.overlap);
      sliding.push_back(c.sliding);
    }
    py::array_t<bool> s(py::ssize_t(sliding.size()));
    for (std::size_t k = 0; k < sliding.size(); ++k) s.mutable_data()[k] = sliding[k];
    return arrays({{"a", ints_of(a)},
                   {"b", ints_of(b)},
                   {"normal", pairs_of(normal)},
                   {"point", pairs_of(point)},
                   {"normal_force", vector_of(fn)},
                   {"tangential_force", vector_of(fs)},
                   {"overlap", vector_of(overlap)},
                   {"sliding", s}});
  }

  py::object pore_grid() const {
    const PoreFluid* f = pore_fluid(*view().ctx);
    if (!f) return py::none();
    const PoreGrid& g = f->grid();
    std::vector<double> x, y;
    for (int i = 0; i < g.nx(); ++i) x.push_back(g.x0() + (i + 0.5) * g.dx());
    for (int j = 0; j < g.ny(); ++j) y.push_back(g.y0() + (j + 0.5) * g.dy());
    return arrays({{"x", vector_of(x)},
                   {"y", vector_of(y)},
                   {"u", grid_of(f->pressure(), g.nx(), g.ny())},
                   {"porosity", grid_of(f->porosity(), g.nx(), g.ny())},
                   {"permeability", grid_of(f->permeability(), g.nx(), g.ny())}});
  }

 private:
  const StepView& view() const {
    const StepView* v = run_->view();
    if (!v) throw std::logic_error("porebox: the Simulation is not at a step");
    return *v;
  }

  // On the run's thread, the caller waiting: Python's dispatcher, its exception kept to
  // be raised in the caller and the run failed with its message.
  bool call_back(const StepView& v) {
    py::gil_scoped_acquire held;
    try {
      return callback_(v.id.stage_step).cast<bool>();
    } catch (py::error_already_set& e) {
      const std::string what = e.what();
      failure_ = std::current_exception();
      throw std::runtime_error("a callback raised " + what);
    } catch (const py::cast_error&) {
      throw std::runtime_error("a callback's dispatcher returned something other than a bool");
    }
  }

  std::unique_ptr<LiveRun> run_;
  py::function callback_;
  std::exception_ptr failure_;
};

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<Simulation>(m, "Simulation")
      .def(py::init<const std::string&, const std::string&, const std::vector<std::string>&, const std::string&, bool,
                    bool>(),
           py::arg("text"), py::arg("file"), py::arg("overrides"), py::arg("out_dir"), py::arg("force"),
           py::arg("progress"))
      .def("set_callback", &Simulation::set_callback)
      .def("advance", &Simulation::advance)
      .def("close", &Simulation::close)
      .def_property_readonly("started", &Simulation::started)
      .def_property_readonly("finished", &Simulation::finished)
      .def_property_readonly("at_step", &Simulation::at_step)
      .def_property_readonly("exit_code", &Simulation::exit_code)
      .def_property_readonly("said", &Simulation::said)
      .def_property_readonly("errors", &Simulation::errors)
      .def("where", &Simulation::where)
      .def("measures", &Simulation::measures)
      .def("bodies", &Simulation::bodies)
      .def("contacts", &Simulation::contacts)
      .def("pore_grid", &Simulation::pore_grid);
}

}  // namespace porebox
