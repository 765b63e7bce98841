# Proofs: static_assert only, one file per header, built by every plain build (never left out
# of the default target), so a failing proof fails the build.
add_library(hamilton_proofs OBJECT
  concepts.cpp rational.cpp complex.cpp quaternion.cpp rotation.cpp std_complex.cpp
  math_table.cpp axis_angle.cpp functions.cpp rotation_vector.cpp constructions.cpp from_matrix.cpp euler.cpp random.cpp motion.cpp squad.cpp symmetry.cpp)
target_link_libraries(hamilton_proofs PRIVATE hamilton::hamilton hamilton_project_options)
target_sources(hamilton_proofs PRIVATE attitude.cpp)

add_subdirectory(compile_fail)
target_sources(hamilton_proofs PRIVATE contract_mode.cpp user_contract.cpp)
# The 4096-entry rotation-matrix tables under the default constexpr limits
target_sources(hamilton_proofs PRIVATE rotation_table.cpp)
