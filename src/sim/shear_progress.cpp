#include "sim/shear_progress.h"

#include <sstream>

#include "sim/cyclic_loading.h"

namespace porebox {

ShearProgress::ShearProgress(std::ostream* out, const char* method, const CyclicLoading* cyclic, double end)
    : bar_(out, std::string("shear ") + method), cyclic_(cyclic), end_(end) {}

void ShearProgress::on_between_steps(StepContext& ctx) {
  const Assembly& a = ctx.a;
  if (a.steps % kEvery != 0) return;
  std::ostringstream d;
  d.precision(2);
  if (cyclic_) {
    d << std::fixed << "cycle " << cyclic_->cycles(a.time) << ", ru " << cyclic_->ru(mean_pore_pressure(ctx))
      << ", strain " << 100 * ctx.strain << "%";
    bar_.update(a.steps, cyclic_->cycles(a.time) / end_, d.str());
  } else {
    d << std::fixed << "strain " << 100 * ctx.strain << "%";
    bar_.update(a.steps, ctx.strain / end_, d.str());
  }
}

void ShearProgress::done(const StepContext& ctx) {
  std::ostringstream d;
  d.precision(2);
  if (cyclic_) d << std::fixed << "cycle " << cyclic_->cycles(ctx.a.time) << " (" << cyclic_->stop_reason() << ")";
  else d << std::fixed << "reached " << 100 * ctx.strain << "% axial strain";
  bar_.done(d.str());
}

}  // namespace porebox
