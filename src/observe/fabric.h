#pragma once
// Fabric of the grain skeleton (Figs. 12-14): how the contacts between inner grains
// are oriented and how the normal force is spread over the orientations.
//
// Only grain-grain contacts that carry force are counted (beads and walls are
// boundaries, not skeleton). An orientation theta is the angle of the contact
// normal, folded into [0, 180) degrees (n and -n are the same contact).
//
//   fabric tensor     phi_ij = (1/N) sum_c n_i n_j            (trace 1)
//   force tensor      chi_ij = sum_c fn n_i n_j / sum_c fn    (trace 1)
// Their second-order Fourier fits E(theta) = (1/2pi)[1 + a cos 2(theta - theta_a)]
// (Rothenburg & Bathurst 1989) have a = 2 (phi_1 - phi_2), phi_1 >= phi_2 the
// eigenvalues, and theta_a the direction of the major eigenvector; the same for chi
// gives the anisotropy of the contact forces a_f.
#include <string>
#include <vector>

#include "engine/dem_world.h"

namespace porebox {

struct Anisotropy {
  double xx = 0.5, yy = 0.5, xy = 0.0;  // the tensor, -
  double a = 0.0;                       // 2 (lambda_1 - lambda_2), -
  double direction_deg = 90.0;          // of the major principal direction, in [0, 180)
};
// a and direction of a symmetric 2x2 tensor of trace 1.
Anisotropy anisotropy_of(double xx, double yy, double xy);

struct Fabric {
  static constexpr int kBins = 36;   // 5-degree bins over [0, 180)
  int contacts = 0;                  // grain-grain contacts with fn > 0
  int count[kBins] = {};             // contacts per orientation bin
  double force_sum[kBins] = {};      // normal force per bin, N
  Anisotropy orientation, force;
  double mean_force(int bin) const { return count[bin] ? force_sum[bin] / count[bin] : 0.0; }
};

Fabric measure_fabric(const DemWorld& w);

// CSV: bin_lo_deg, bin_hi_deg, contacts, fraction, mean_normal_force_N, mean_force_normalised.
std::string fabric_csv(const Fabric& f);

}  // namespace porebox
