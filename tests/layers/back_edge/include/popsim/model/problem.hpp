// A deliberate back-edge: the model layer reaching up into the scenario layer.
#pragma once
#include "popsim/scenario/scenario.hpp"
