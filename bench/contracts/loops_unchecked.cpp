// The loops with no check at all: the unchecked forms the public functions are built on.
#define HAMILTON_CONTRACT_MODE HAMILTON_CONTRACT_IGNORE
#include "loops.hpp"
#define LOOP_SUFFIX unchecked
#define ROTATE hamilton::detail::unchecked_rotate
#define TO_MATRIX hamilton::detail::unchecked_to_matrix
#define NORMALIZE hamilton::detail::unchecked_normalize
#define INVERSE hamilton::detail::unchecked_inverse
#define DIVIDE hamilton::detail::unchecked_divide
#include "loops.ipp"
