#pragma once

/// The classic closed-form delta kinematics as published by mzavatsky (2009, Trossen Robotics
/// forum, "Delta robot kinematics"), ported straight to double: the baseline the kinematics
/// benchmark measures deltalab::core against.
///
/// Same convention as docs/design.md §3 (it is where the convention comes from). The geometry is
/// the default lab robot as compile-time constants, as in the original. Angles [deg], lengths [mm].
/// The functions keep their original names and signatures so they can be compared with the post
/// line by line; they do no input, limit or singularity checks.

namespace deltalab::bench::classic {

/// Forward kinematics (θ1, θ2, θ3) [deg] → (x0, y0, z0) [mm]. 0 = ok, −1 = no such position.
int delta_calcForward(double theta1, double theta2, double theta3, double& x0, double& y0,
                      double& z0);

/// Angle θ [deg] of the arm swinging in the YZ plane for the point (x0, y0, z0) [mm]; outer knee.
/// 0 = ok, −1 = no such position.
int delta_calcAngleYZ(double x0, double y0, double z0, double& theta);

/// Inverse kinematics (x0, y0, z0) [mm] → (θ1, θ2, θ3) [deg]. 0 = ok, −1 = no such position.
int delta_calcInverse(double x0, double y0, double z0, double& theta1, double& theta2,
                      double& theta3);

} // namespace deltalab::bench::classic
