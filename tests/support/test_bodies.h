#pragma once
// Body specs shared by tests and benchmarks.
#include "hypan/engine/bodies.h"

namespace hypan::testing_support {

// A tangent-ogive nose plus cylinder, other fields at their defaults.
inline engine::BodySpec OgiveCylinder(double nose_length, double diameter, double cylinder_length) {
  engine::BodySpec s;
  s.kind = "ogive-cylinder";
  s.nose_length = nose_length;
  s.diameter = diameter;
  s.cylinder_length = cylinder_length;
  return s;
}

// A sharp cone of unit length, paneled axial x circumferential (half: y >= 0, mirrored).
inline engine::BodySpec Cone(double half_angle_deg, int axial, int circumferential, bool half = false) {
  engine::BodySpec s;
  s.kind = "cone";
  s.half_angle_deg = half_angle_deg;
  s.axial_panels = axial;
  s.circumferential_panels = circumferential;
  s.half_body = half;
  return s;
}

}  // namespace hypan::testing_support
