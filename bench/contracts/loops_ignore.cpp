// The loops in IGNORE mode, through the public functions.
#define HAMILTON_CONTRACT_MODE HAMILTON_CONTRACT_IGNORE
#include "loops.hpp"
#define LOOP_SUFFIX ignore
#define ROTATE hamilton::rotate
#define TO_MATRIX hamilton::to_matrix
#define NORMALIZE hamilton::normalize
#define INVERSE hamilton::inverse
#define DIVIDE(p, q) ((p) / (q))
#include "loops.ipp"
