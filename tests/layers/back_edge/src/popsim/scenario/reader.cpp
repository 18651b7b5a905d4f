// A layer above agents may use its public headers, not its internals.
#include "popsim/agents/detail/engine.hpp"
