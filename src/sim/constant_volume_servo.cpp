#include "sim/constant_volume_servo.h"

#include "base/state_fields.h"

namespace porebox {

void ConstantVolumeServo::on_boundary(StepContext& ctx) {
  s_.cell_pressure = servo_.update(s_.cell_pressure, ctx.m.area, area0_, ctx.a.dt, s_.area_strain_prev);
  ctx.cell_pressure = s_.cell_pressure;
}

std::string ConstantVolumeServo::state() const { return encode_fields(s_); }

void ConstantVolumeServo::restore(const std::string& bytes, const std::string& file) {
  decode_fields(bytes, s_, file, "checkpoint (constant-volume servo)");
}

}  // namespace porebox
