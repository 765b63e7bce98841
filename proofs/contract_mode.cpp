// proofs/contract_mode.cpp: the default contract mode follows assert (this file is built in
// every build: the RelWithDebInfo ones define NDEBUG, the Debug one does not).
#include <hamilton/config.hpp>

#ifdef NDEBUG
static_assert(HAMILTON_CONTRACT_MODE == HAMILTON_CONTRACT_IGNORE, "with NDEBUG, the default mode is IGNORE");
#else
static_assert(HAMILTON_CONTRACT_MODE == HAMILTON_CONTRACT_ENFORCE, "without NDEBUG, the default mode is ENFORCE");
#endif
