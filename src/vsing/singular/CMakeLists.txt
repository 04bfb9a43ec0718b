# The singular set of n object points as a value every tool works on: the exact solver (GMP through
# core/exact_poly.h), the SingularSet type (kind, certificate, centres, distance), its JSON. Below map,
# reconstruct, servo and validate, above core.
vsing_add_library(singular
  SOURCES singular_set.cpp near_singular.cpp visibility.cpp singular_set_json.cpp
  DEPS vsing::core vsing::io
  PRIVATE_DEPS TBB::tbb NLopt::nlopt)
install(TARGETS vsing_singular EXPORT vsingTargets)
