// camera_moves.h: the moves of a camera, as the viewer's mouse and keys and
// the built-in orbit of `play` make them.
//
// Every move works in world space, in double, on a copy of the camera and
// rounds the result to the camera's floats once:
//   rotate_camera  eye, target and up turned by an angle about an axis
//                  through a centre (the orbit of camera_path.h);
//   orbit_camera   the eye turned about the target: yaw about the camera's up,
//                  pitch about its right axis (mouse drag);
//   fly_camera     eye and target moved together along the view's forward,
//                  right and up directions (W/S, D/A, E/Q);
//   zoom_camera    the eye moved towards the target by a factor (scroll).
// A move that would leave no usable camera (up parallel to the view, eye on
// the target) returns the camera unchanged.
#ifndef LINESPACE_APP_CAMERA_MOVES_H
#define LINESPACE_APP_CAMERA_MOVES_H

#include <array>

#include "common/scene.h"

namespace ls {

Camera rotate_camera(const Camera& camera, const std::array<double, 3>& centre, const std::array<double, 3>& axis,
                     double radians);
Camera orbit_camera(const Camera& camera, double yaw_radians, double pitch_radians);
// Distances in world units.
Camera fly_camera(const Camera& camera, double forward, double right, double up);
// factor < 1 moves closer; factor > 1 farther.
Camera zoom_camera(const Camera& camera, double factor);

}  // namespace ls

#endif
