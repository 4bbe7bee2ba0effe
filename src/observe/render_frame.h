#pragma once
// A frame of the specimen as a PNG (the scene's frames): grains coloured by a field,
// membrane beads in grey, walls, the contact force network (line width
// proportional to the normal force), the pore grid as a translucent heat map,
// displacement arrows since shear began, colour bars and a caption.
// Built only when the scene declares `frames`.
#include <string>
#include <vector>

#include "specimen/assembly.h"
#include "observe/image.h"
#include "observe/local_strain.h"
#include "fluid/pore_fluid.h"

namespace porebox {

struct FrameInput {
  const Assembly* assembly = nullptr;
  const std::vector<BodyPose>* reference = nullptr;  // poses at the start of shear
  const PoreFluid* fluid = nullptr;                  // nullptr: no pore grid
  std::string caption;                               // e.g. "test1  axial strain 10.00 %  t = 0.2 s"
};

Image render_frame(const FrameInput& in, const Frames& params);

}  // namespace porebox
