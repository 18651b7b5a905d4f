// Numbers typed on the command line, read the way a scenario file reads them: whole numbers
// (--seed, --replicates, --threads, --N), so that `--N 1e3,1e4` works because `agents.N = 1e6`
// does: a TOML integer (1000, 1_000, 0x3e8) or a float that is a whole number (1e3, 1000.0);
// and real numbers (--tail, --near): a TOML integer or float (0.25, 2.5e-1, 1).
#pragma once

#include <optional>
#include <string>

namespace popsim {

// The number `text` stands for; nullopt when it is not a whole number (or is one of magnitude
// 9e15 or more written as a float, which a double no longer holds exactly).
std::optional<long long> parse_whole_number(const std::string& text);

// The finite number `text` stands for; nullopt when it is none (nan and inf included).
std::optional<double> parse_real_number(const std::string& text);

}  // namespace popsim
