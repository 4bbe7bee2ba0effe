#pragma once
// Polar roses of the fabric (Figs. 12-14) as one PNG: contact normal orientations
// (fraction of contacts per 5-degree bin) and mean normal force per orientation
// normalised by its maximum; each bin drawn at theta and theta + 180 degrees.
#include <string>

#include "observe/fabric.h"
#include "observe/image.h"

namespace porebox {

Image render_rose(const Fabric& f, const std::string& caption);

}  // namespace porebox
