// The MPI calls the distributed ensemble makes (distributed_mpi.cpp), as a table of plain C
// functions that the MPI module (src/mpi_module/popsim_mpi.cpp, popsim_mpi.so) fills in.
//
// Why a module: linking OpenMPI into the program costs every start about 1.4 ms of CPU
// (nine libraries), also for the runs that never use MPI (`popsim --version`, `check`, a
// mean field). The program opens the module with dlopen only when it was started by mpirun or
// srun (mpi_module_loader.cpp), so only then are OpenMPI's libraries loaded. No MPI type crosses
// this table: sources and tags are ints (kMpiAny for MPI_ANY_SOURCE / MPI_ANY_TAG), data are bytes
// or int32 (PopsimMpiData), every call answers with MPI's error code (0: MPI_SUCCESS).
#pragma once

extern "C" {

enum PopsimMpiData { kPopsimMpiBytes = 0, kPopsimMpiInt32 = 1 };

struct PopsimMpiCalls {
  int version;  // kPopsimMpiCallsVersion of the module that filled the table in
  // MPI_Init_thread with MPI_THREAD_FUNNELED (only the main thread of a rank talks to other
  // ranks); this rank and the size of MPI_COMM_WORLD.
  int (*init)(int* argc, char*** argv, int* rank, int* size);
  int (*finalize)();
  int (*abort)(int status);
  // MPI_Probe (blocking != 0) or MPI_Iprobe on MPI_COMM_WORLD: whether a message has arrived,
  // and its source, tag and length in elements of `data`.
  int (*probe)(int source, int tag, int blocking, int data, int* arrived, int* found_source,
               int* found_tag, int* count);
  int (*receive)(void* buffer, int count, int data, int source, int tag);
  int (*send)(const void* buffer, int count, int data, int destination, int tag);
  // MPI_Ibcast of one int from rank 0, then MPI_Test until it is done (one at a time).
  int (*start_broadcast)(int* value);
  int (*test_broadcast)(int* done);
};

// The module's one exported function: its table, or null if it cannot serve this caller.
typedef const PopsimMpiCalls* (*PopsimMpiCallsFunction)(int caller_version);
}

namespace popsim {

// Raised whenever the table changes; the module refuses a caller of another version.
inline constexpr int kPopsimMpiCallsVersion = 1;
inline constexpr int kMpiAny = -1;  // any source or tag
inline constexpr const char* kPopsimMpiCallsSymbol = "popsim_mpi_calls";

// The module's table, opened at the first call (dlopen: $POPSIM_MPI_MODULE if set, else
// popsim_mpi.so next to the program, then in the installed library folder); throws
// RuntimeFailure naming each path tried and why it failed.
const PopsimMpiCalls& mpi_calls();

}  // namespace popsim
