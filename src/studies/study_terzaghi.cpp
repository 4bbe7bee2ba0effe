// Terzaghi's 1D consolidation on the pore grid against the series solution
// (verification_cases.h): a grid size, the theta scheme's alpha, the time step, the
// paper's fixed-point iteration against the direct solve.
#include <iomanip>
#include <ostream>

#include "studies/study_kind.h"
#include "studies/study_variants.h"
#include "sim/verification_cases.h"
#include "base/run_status.h"

namespace porebox {

namespace {

class TerzaghiStudy : public StudyKind {
 public:
  const std::vector<Measure>& measures() const override {
    static const std::vector<Measure> m = {
        {"pressure_rms_error", "RMS over the cells of (u - u_exact) / u0 at Tv (closed form: Terzaghi's series)"},
        {"pressure_max_error", "max over the cells of |u - u_exact| / u0 at Tv"},
        {"degree_error", "|U - U_exact|, degree of consolidation at Tv"}};
    return m;
  }
  std::vector<std::string> extras() const override { return {"fixed_point_bound"}; }
  bool closed_form() const override { return true; }
  void check(const Study& s, const json& p, const std::string& path) const override { read_case<TerzaghiCase>(s, p, path); }
  void run(const Study& s, const StudyVariant&, const json& p, const std::string&, std::ostream&, VariantResult& r) const override {
    const TerzaghiCase c = read_case<TerzaghiCase>(s, p, "/");
    TerzaghiResult t;
    r.wall_time_s = timed([&] { t = terzaghi_consolidation(c); });
    r.dt_s = t.dt;
    r["fixed_point_bound"] = t.fixed_point_bound;
    if (t.diverged) {
      r.status = RunStatus::diverged;
      r.message = t.message;
    } else {
      r["pressure_rms_error"] = t.rms_error;
      r["pressure_max_error"] = t.max_error;
      r["degree_error"] = t.degree_error;
    }
  }
  void describe(const VariantResult& r, std::ostream& os) const override {
    os << "  fixed_point_bound " << std::setprecision(3) << r.number("fixed_point_bound");
  }
};

}  // namespace

const StudyKind& terzaghi_study() {
  static const TerzaghiStudy k;
  return k;
}

}  // namespace porebox
