#pragma once
// A point or vector in the plane, m or m/s: what the engine's interface speaks in.
// The arithmetic is Box2D's b2Vec2's, operation for operation, so code that moved
// from b2Vec2 to Vec2 computes the same bits.
#include <cmath>

namespace porebox {

struct Vec2 {
  double x = 0, y = 0;
  Vec2() = default;
  Vec2(double x_, double y_) : x(x_), y(y_) {}
  Vec2 operator-() const { return Vec2(-x, -y); }
  void operator+=(const Vec2& v) { x += v.x; y += v.y; }
  void operator-=(const Vec2& v) { x -= v.x; y -= v.y; }
  double Length() const { return std::sqrt(x * x + y * y); }
  double LengthSquared() const { return x * x + y * y; }
};

inline Vec2 operator+(const Vec2& a, const Vec2& b) { return Vec2(a.x + b.x, a.y + b.y); }
inline Vec2 operator-(const Vec2& a, const Vec2& b) { return Vec2(a.x - b.x, a.y - b.y); }
inline Vec2 operator*(double s, const Vec2& a) { return Vec2(s * a.x, s * a.y); }
inline double dot(const Vec2& a, const Vec2& b) { return a.x * b.x + a.y * b.y; }

}  // namespace porebox
