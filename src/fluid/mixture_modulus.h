#pragma once
// Eq. (4): the bulk modulus of pore water and grains together at porosity n,
//   1 / B = n / Bw + (1 - n) / Bp,  Pa.
namespace porebox {

inline double mixture_modulus(double n, double water_bulk_modulus, double grain_bulk_modulus) {
  return 1.0 / (n / water_bulk_modulus + (1.0 - n) / grain_bulk_modulus);
}

}  // namespace porebox
