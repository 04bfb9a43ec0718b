// A project outside vsing that finds it with find_package(vsing) and uses its installed targets.
#include <iostream>
#include "vsing/core/cylinder.h"
int main() {
  const vsing::Points3 p = {vsing::Vec3(0, 0, 0), vsing::Vec3(0.3, 0, 0), vsing::Vec3(0, 0.4, 0)};
  std::cout << vsing::singularity_cylinder(p).radius << "\n";
}
