// A deliberate violation: the Python module reaches into an internal header of the agents.
#include "popsim/agents/detail/engine.hpp"
#include "popsim/io/summary.hpp"
