// The head-on collision of two disks (verification_cases.h) against the curve's
// reference run and the closed form of the contact's duration.
#include <cmath>

#include "studies/study_kind.h"
#include "studies/study_variants.h"
#include "sim/verification_cases.h"

namespace porebox {

namespace {

class TwoDiskStudy : public StudyKind {
 public:
  const std::vector<Measure>& measures() const override {
    static const std::vector<Measure> m = {
        {"duration_error", "|t_c - t_c,ref| / t_c,ref, contact duration against the reference run"},
        {"restitution_error", "|e - e_ref|, restitution against the reference run"},
        {"duration_error_exact", "|t_c - t_c,exact| / t_c,exact against pi sqrt(m_eff / kn) (damped: two quarter periods)"}};
    return m;
  }
  std::vector<std::string> extras() const override { return {"steps", "duration_s", "restitution", "max_overlap_m"}; }
  void check(const Study& s, const json& p, const std::string& path) const override { read_case<CollisionCase>(s, p, path); }
  void run(const Study& s, const StudyVariant&, const json& p, const std::string&, std::ostream&, VariantResult& r) const override {
    const CollisionCase c = read_case<CollisionCase>(s, p, "/");
    CollisionResult t;
    r.wall_time_s = timed([&] { t = head_on_collision(c); });
    r.dt_s = t.dt;
    r["steps"] = t.steps;
    r["duration_s"] = t.duration;
    r["restitution"] = t.restitution;
    r["max_overlap_m"] = t.max_overlap;
    r["duration_exact_s"] = collision_duration_exact(c);
    r["restitution_exact"] = collision_restitution_exact(c);
  }
  void errors(const std::string&, const VariantResult& ref, VariantResult& r) const override {
    r["duration_error"] = std::fabs(r.number("duration_s") / ref.number("duration_s") - 1);
    r["restitution_error"] = std::fabs(r.number("restitution") - ref.number("restitution"));
    r["duration_error_exact"] = std::fabs(r.number("duration_s") / r.number("duration_exact_s") - 1);
  }
};

}  // namespace

const StudyKind& two_disk_study() {
  static const TwoDiskStudy k;
  return k;
}

}  // namespace porebox
