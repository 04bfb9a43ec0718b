// The small campaign scenario the validate command tests share (10 starts, a classical and an eq. (7)
// controller, 1 s runs in blocks of 4): fast enough for end-to-end runs, big enough for shards and merges.
#pragma once

namespace vsing::test {

inline constexpr const char* kSmallCampaignYaml =
    "name: cli\npoints:\n  - [0.10, 0.00, 0.0]\n  - [-0.05, 0.08, 0.0]\n  - [-0.07, -0.06, 0.0]\n"
    "validate:\n  seed: 2\n  count: 10\n  region: {kind: shell, distance: [0.03, 0.25], height: [0.35, 0.6]}\n"
    "  desired: {centre: [-0.28, -0.04, 0.5]}\n  duration: 1.0\n  block_size: 4\n  cloud_stride: 25\n"
    "  bootstrap: 200\n  pose_check: {runs: 1, samples: 20, stride: 50}\n"
    "  controllers:\n    - {name: classical, controller: {kind: classical}}\n"
    "    - {name: eq7, controller: {visual: {weight: 1.0, gain: 1.0}}}\n";

}  // namespace vsing::test
