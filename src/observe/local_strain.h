#pragma once
// Local shear strain of each grain, the shear-band indicator of the frames.
//
// For grain i with contact neighbours j (grains and beads touching it now), the
// displacement gradient G that best maps the reference branch vectors onto the
// relative displacements, min_G sum_j |du_ij - G dX_ij|^2, is
//   G = (sum_j du_ij dX_ij^T) (sum_j dX_ij dX_ij^T)^-1,
// dX from the reference positions (start of shear), du the displacements since.
// With eps = (G + G^T) / 2 the grain's shear strain is the engineering maximum
// gamma = 2 sqrt(((eps_xx - eps_yy) / 2)^2 + eps_xy^2). NaN where the neighbours do
// not span the plane (fewer than two, or collinear).
#include <vector>

#include "engine/dem_world.h"

namespace porebox {

struct BodyPose {
  double x = 0, y = 0, angle = 0;  // m, m, rad
  template <class V>
  void fields(V& v) {
    v("x", x);
    v("y", y);
    v("angle", angle);
  }
};

std::vector<BodyPose> poses(const DemWorld& w);  // every body's current pose, by id

// gamma per body id (NaN for walls, beads and undetermined grains), -.
std::vector<double> local_shear_strain(const DemWorld& w, const std::vector<BodyPose>& reference);

// Mean gamma of the most strained tenth of the grains over the mean of all (finite
// values): about 2 for a homogeneous field with DEM noise, larger when a band carries the
// strain, -.
double localisation_index(const std::vector<double>& gamma);

}  // namespace porebox
