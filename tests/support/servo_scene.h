// A random servo scene for tests: a triangle of object points, unit S, a random desired view.
#pragma once

#include <random>

#include "support/random_scene.h"
#include "vsing/core/fisher.h"
#include "vsing/servo/task.h"

namespace vsing::test {

inline servo::ServoScene random_servo_scene(std::mt19937& rng, double sigma = 1.0) {
  servo::ServoScene scene;
  scene.points = random_triangle(rng);
  scene.s = NoiseModel::uniform(3, sigma).information_diagonal();
  scene.w_T_desired = random_view(rng, scene.points);
  scene.desired = observe(scene.w_T_desired, scene.points);
  return scene;
}

}  // namespace vsing::test
