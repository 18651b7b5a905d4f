// Parameter sweeps: `--sweep KEY=V1,V2,...` (repeatable) spans the cartesian product of the
// values; each point is a list of scenario overrides and a folder DIR/<key>=<value>/... (one
// level per sweep option, in the order given).
#pragma once

#include <string>
#include <vector>

#include "popsim/scenario/scenario.hpp"

namespace popsim {

struct SweepAxis {
  std::string key;
  std::vector<std::string> values;  // TOML values, as for --set
};

struct SweepPoint {
  std::vector<Override> overrides;  // one per axis, in axis order
  std::string folder;               // relative: "<key1>=<v1>/<key2>=<v2>"
};

// Parses "KEY=V1,V2,...". Commas inside [...] or quotes do not split, so array values work:
// initial.x=[0.5,0.5],[0.9,0.1]. Throws InputError naming `option` when there is no key, no
// value, an empty value, a repeated value or unbalanced brackets/quotes.
SweepAxis parse_sweep(const std::string& text, const std::string& option = "--sweep");

// The cartesian product, first axis outermost (the last axis varies fastest). Throws
// InputError when a key is swept twice or two points would share a folder. No axes: one point
// with no overrides and folder "".
std::vector<SweepPoint> expand_sweep(const std::vector<SweepAxis>& axes,
                                     const std::string& option = "--sweep");

// "<key>=<value>" with both made safe as a file name: quotes, brackets and spaces are
// dropped, commas become '_' and any other character outside [A-Za-z0-9._+-] becomes '_'.
std::string sweep_folder_name(const std::string& key, const std::string& value);

}  // namespace popsim
