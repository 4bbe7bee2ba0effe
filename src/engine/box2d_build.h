#pragma once
// The one include of Box2D in porebox: it proves at compile time that we link the
// Box2D built from third_party_patches (double precision, millimetre length units).
#include <box2d/box2d.h>

#include <type_traits>

#ifndef B2_POREBOX_DOUBLE
#error "porebox needs Box2D patched by third_party_patches/01-double-precision.sh"
#endif
static_assert(std::is_same<decltype(b2Vec2::x), double>::value, "Box2D must be the double-precision build");
static_assert(std::is_same<decltype(b2Transform::q.s), double>::value, "Box2D rotations must be double");
static_assert(b2_lengthUnitsPerMeter == 0.001, "Box2D must be built with millimetre length units (patch 02)");

namespace porebox {
constexpr const char* kBox2DVersion = "2.4.1";
constexpr const char* kBox2DBuild = "double precision, b2_lengthUnitsPerMeter = 0.001";
}  // namespace porebox
