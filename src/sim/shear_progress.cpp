#include "sim/shear_progress.h"

#include <sstream>


namespace porebox {

ShearProgress::ShearProgress(std::ostream* out, const char* method, double end)
    : bar_(out, std::string("shear ") + method), end_(end) {}

void ShearProgress::on_between_steps(StepContext& ctx) {
  const Assembly& a = ctx.a;
  if (a.steps % kEvery != 0) return;
  std::ostringstream d;
  d.precision(2);
  if (ctx.cycle) {
    d << std::fixed << "cycle " << ctx.cycle->cycles << ", ru " << ctx.cycle->ru << ", strain " << 100 * ctx.strain << "%";
    bar_.update(a.steps, ctx.cycle->cycles / end_, d.str());
  } else {
    d << std::fixed << "strain " << 100 * ctx.strain << "%";
    bar_.update(a.steps, ctx.strain / end_, d.str());
  }
}

void ShearProgress::done(const StepContext& ctx) {
  std::ostringstream d;
  d.precision(2);
  if (ctx.cycle)
    d << std::fixed << "cycle " << ctx.cycle->cycles << " (" << (ctx.cycle->end_reason ? ctx.cycle->end_reason : "") << ")";
  else d << std::fixed << "reached " << 100 * ctx.strain << "% axial strain";
  bar_.done(d.str());
}

}  // namespace porebox
