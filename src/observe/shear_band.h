#pragma once
// The void ratio inside the shear band against outside it. The interior region
// (interior_void_ratio.h) is cut into cells kBandCellDiameters mean diameters square;
// each cell's local shear strain is the mean of its grains' (local_strain.h, grains by
// centre), and the cells split into two classes at the threshold that best separates
// their strains (Otsu 1979: the largest between-class variance, cells weighted by
// area). The band is the more strained class. Each class's e = (A - A_solid) / A_solid
// over its cells, the grains' areas exact.
#include <cmath>
#include <vector>

#include "observe/interior_void_ratio.h"

namespace porebox {

constexpr int kBandCellDiameters = 4;  // -, cell side in mean diameters (strips of the region)

struct ShearBandVoidRatios {
  double band = NAN, outside = NAN;  // -, void ratios
  double band_area_fraction = NAN;   // -, of the region's area
  double strain_threshold = NAN;     // -, the local shear strain that splits the classes
};

// `gamma` per body id (local_shear_strain), the region's strips one mean diameter high.
ShearBandVoidRatios shear_band_void_ratios(const std::vector<Rect>& strips, const std::vector<Disk>& disks,
                                           const std::vector<Vec2>& centres, const std::vector<double>& gamma,
                                           double mean_diameter);

// The threshold of Otsu's method over values with weights: the split between sorted
// values that maximises w0 w1 (m0 - m1)^2; NaN with fewer than two distinct values.
double otsu_threshold(std::vector<double> values, std::vector<double> weights);

}  // namespace porebox
