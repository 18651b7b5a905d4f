// Whether write_file_atomically (atomic_file.hpp) flushes each file to the disk (fsync) before
// renaming it into place, so that a crash of the machine cannot leave an empty or partial file
// under the final name. On unless turned off for the whole process (`popsim --no-sync`): an
// fsync costs 1-30 ms on a shared virtual disk, more than the whole run of a small mean field,
// and a script of many small runs may prefer to sync once itself. Without it, a killed
// *process* still leaves the previous file or the whole new one (the rename is atomic); only a
// crash of the machine within seconds of the write can lose it.
#pragma once

namespace popsim {

void set_durable_writes(bool durable);

}  // namespace popsim
