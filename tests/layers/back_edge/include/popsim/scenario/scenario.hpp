// Allowed: the scenario layer builds on the model layer.
#pragma once
#include "popsim/model/problem.hpp"
