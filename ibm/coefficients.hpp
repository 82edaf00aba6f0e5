#pragma once
// Drag, lift, pitching torque and rotational torque coefficients of one particle (paper eqs 10 to
// 13; design conventions): with the relative velocity u (unit e_u), the symmetry axis a and the
// volume-equivalent diameter d,
//   e_L  lift direction: in the plane of u and a, perpendicular to u, on the side away from the
//        axis, -(a - (a . e_u) e_u) normalised with a folded to lean downstream (the Stokes law
//        C_L = (C_D90 - C_D0) sin(phi) cos(phi) of a prolate body is then positive); for a along
//        or across u, where that plane is not defined, the fallback plane normal n gives
//        e_L = e_u x n,
//   e_n  = e_L x e_u, the normal of that plane: a positive pitching torque about it turns the
//        axis away from the stream, towards broadside,
//   C_D = F . e_u / (rho/2 |u|^2 pi d^2/4),   C_L = F . e_L / (rho/2 |u|^2 pi d^2/4),
//   C_T = T . e_n / (rho/2 |u|^2 pi d^3/8),
//   C_R = -T . e_Omega / (rho/2 (d/2)^5 |Omega|^2)  (the paper prints (d/2)^3; eq 13 corrected),
// so that C_R > 0 for a torque that resists the rotation. Forces and torques per unit density
// (rho = 1) as the IBM gives them.
#include "core/math.hpp"

namespace shapeflow::ibm {

struct Coefficients {
  double drag = 0, lift = 0, pitching = 0, rotational = 0;
};

struct FlowFrame {
  Vec3 stream, lift, normal;  // e_u, e_L, e_n
};

FlowFrame flow_frame(const Vec3& relative_velocity, const Vec3& axis,
                     const Vec3& fallback_normal = Vec3(0, -1, 0));

Coefficients translation_coefficients(const Vec3& force, const Vec3& torque,
                                      const Vec3& relative_velocity, const Vec3& axis, double d_eq);

double rotational_coefficient(const Vec3& torque, const Vec3& angular_velocity, double d_eq);

// The angle of attack in degrees, folded into [0, 90].
double angle_of_attack(const Vec3& relative_velocity, const Vec3& axis);

}  // namespace shapeflow::ibm
