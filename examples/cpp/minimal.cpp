// The C++ example of README.md: the metrics of L and F at one camera pose, and the singularity cylinder.
#include <iostream>
#include "vsing/core/evaluate.h"
#include "vsing/core/fisher.h"

int main() {
  const vsing::Points3 pts = {{0.10, 0.0, 0.0}, {-0.05, 0.08, 0.0}, {-0.07, -0.06, 0.0}};
  const vsing::Cylinder cyl = vsing::singularity_cylinder(pts);  // axis, circumcentre, radius
  const vsing::EvalContext ctx{pts, vsing::NoiseModel::uniform(3, 1.0).information_diagonal(),
                               vsing::SingularLocus::of_cylinder(cyl)};
  const vsing::Pose w_T_c = vsing::look_at({0.2, 0.1, 0.5}, {0.0, 0.0, 0.0});  // camera centre, target
  const vsing::PoseEvaluation ev = vsing::evaluate_pose(w_T_c, ctx);
  std::cout.precision(17);
  std::cout << "radius " << cyl.radius << "\nsigma_min " << ev.metrics.sigma_min() << "\ndet_L " << ev.metrics.det_L
            << "\nlambda_min_F " << ev.metrics.lambda_min_F << "\ncyl_distance " << ev.cyl_distance << "\n";
}
