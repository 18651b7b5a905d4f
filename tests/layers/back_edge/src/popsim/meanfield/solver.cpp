// A sibling layer: agents is not below meanfield.
#include "popsim/agents/detail/engine.hpp"
#include "popsim/model/problem.hpp"
