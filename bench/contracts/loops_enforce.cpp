// The loops in ENFORCE mode, through the public functions.
#define HAMILTON_CONTRACT_MODE HAMILTON_CONTRACT_ENFORCE
#include "loops.hpp"
#define LOOP_SUFFIX enforce
#define ROTATE hamilton::rotate
#define TO_MATRIX hamilton::to_matrix
#define NORMALIZE hamilton::normalize
#define INVERSE hamilton::inverse
#define DIVIDE(p, q) ((p) / (q))
#include "loops.ipp"
