// A default controller holding one options struct: the options' bounds are checked by the controller's
// schema (ControllerConfig::check names the key, e.g. "visual.gain"), so a test of one task's or
// constraint's options checks them in place.
#pragma once

#include "vsing/servo/controller.h"

namespace vsing::test {

inline servo::ControllerConfig controller_with(const servo::VisualOptions& o) {
  servo::ControllerConfig c;
  c.visual = o;
  return c;
}
inline servo::ControllerConfig controller_with(const servo::ActiveVisionOptions& o) {
  servo::ControllerConfig c;
  c.active_vision = o;
  return c;
}
inline servo::ControllerConfig controller_with(const servo::PositionOptions& o) {
  servo::ControllerConfig c;
  c.position = o;
  return c;
}
inline servo::ControllerConfig controller_with(const servo::VelocityBoundsOptions& o) {
  servo::ControllerConfig c;
  c.velocity_bounds = o;
  return c;
}
inline servo::ControllerConfig controller_with(const servo::FovOptions& o) {
  servo::ControllerConfig c;
  c.fov = o;
  return c;
}
inline servo::ControllerConfig controller_with(const servo::LambdaMinOptions& o) {
  servo::ControllerConfig c;
  c.lambda_min = o;
  return c;
}

}  // namespace vsing::test
