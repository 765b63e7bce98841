# Included from tests/CMakeLists.txt. The tests whose handler counts and returns need the
# OBSERVE mode; the others run in the mode the build gives (RelWithDebInfo defines NDEBUG, so
# IGNORE), except where a test names its own.
target_compile_definitions(hamilton_test_preconditions PRIVATE HAMILTON_CONTRACT_MODE=HAMILTON_CONTRACT_OBSERVE)
target_compile_definitions(hamilton_test_cgal PRIVATE HAMILTON_CONTRACT_MODE=HAMILTON_CONTRACT_OBSERVE)
