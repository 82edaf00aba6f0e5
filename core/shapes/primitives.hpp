#pragma once
// The primitive shapes, all of revolution about z. Sizes in metres; aspect ratio is the polar
// over the equatorial extent (design conventions).
#include "core/shapes/revolved_shape.hpp"

namespace shapeflow {

class Sphere final : public RevolvedShape {
 public:
  explicit Sphere(double radius);
  static Sphere from_d_eq(double d_eq) { return Sphere(0.5 * d_eq); }
  std::string kind() const override { return "sphere"; }
  std::vector<std::pair<std::string, double>> dimensions() const override;
  MassProperties mass_properties() const override;
  double signed_distance(const Vec3& x) const override;
  Vec3 half_extent() const override { return Vec3::Constant(radius_); }
  std::vector<MeridianSegment> meridian() const override;

 private:
  double radius_;
};

// Semi-axes a (equatorial, x and y) and c (polar, z): prolate for c > a, oblate for c < a.
class Spheroid final : public RevolvedShape {
 public:
  Spheroid(double equatorial_semi_axis, double polar_semi_axis);
  static Spheroid from_d_eq(double d_eq, double aspect_ratio);
  std::string kind() const override { return "spheroid"; }
  std::vector<std::pair<std::string, double>> dimensions() const override;
  MassProperties mass_properties() const override;
  double signed_distance(const Vec3& x) const override;
  bool contains(const Vec3& x) const override;
  Vec3 half_extent() const override { return {a_, a_, c_}; }
  std::vector<MeridianSegment> meridian() const override;

 private:
  double a_, c_;
};

// A circular cylinder of radius R and length H: a disc when H < 2R, a fibre when H > 2R.
class Cylinder final : public RevolvedShape {
 public:
  Cylinder(double radius, double length);
  static Cylinder from_d_eq(double d_eq, double aspect_ratio);
  std::string kind() const override { return "cylinder"; }
  std::vector<std::pair<std::string, double>> dimensions() const override;
  MassProperties mass_properties() const override;
  double signed_distance(const Vec3& x) const override;
  Vec3 half_extent() const override { return {radius_, radius_, 0.5 * length_}; }
  std::vector<MeridianSegment> meridian() const override;

 private:
  double radius_, length_;
};

// A cylinder of radius R and length L capped by two hemispheres (total length L + 2R).
class Spherocylinder final : public RevolvedShape {
 public:
  Spherocylinder(double radius, double cylinder_length);
  static Spherocylinder from_d_eq(double d_eq, double aspect_ratio);
  std::string kind() const override { return "spherocylinder"; }
  std::vector<std::pair<std::string, double>> dimensions() const override;
  MassProperties mass_properties() const override;
  double signed_distance(const Vec3& x) const override;
  Vec3 half_extent() const override { return {radius_, radius_, 0.5 * length_ + radius_}; }
  std::vector<MeridianSegment> meridian() const override;

 private:
  double radius_, length_;
};

// Distance from (y0, y1), y0, y1 >= 0, to the ellipse (x0/e0)^2 + (x1/e1)^2 = 1 (Eberly,
// "Distance from a Point to an Ellipse, an Ellipsoid, or a Hyperellipsoid", 2013: robust
// bisection).
double distance_to_ellipse(double e0, double e1, double y0, double y1);

}  // namespace shapeflow
