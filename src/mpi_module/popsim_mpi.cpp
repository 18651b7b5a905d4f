// popsim_mpi.so, the MPI module of an MPI build: the only code linked with OpenMPI. The program
// opens it with dlopen when it was started by mpirun or srun (src/popsim/ensemble/
// mpi_calls.hpp says why); each function here is one MPI call on MPI_COMM_WORLD.
#include <mpi.h>

#include "mpi_calls.hpp"

namespace {

MPI_Datatype datatype(int data) {
  return data == kPopsimMpiInt32 ? MPI_INT32_T : MPI_BYTE;
}

int any_source(int source) {
  return source == popsim::kMpiAny ? MPI_ANY_SOURCE : source;
}

int any_tag(int tag) {
  return tag == popsim::kMpiAny ? MPI_ANY_TAG : tag;
}

int init(int* argc, char*** argv, int* rank, int* size) {
  int provided = 0;
  if (const int error = MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided)) return error;
  if (const int error = MPI_Comm_rank(MPI_COMM_WORLD, rank)) return error;
  return MPI_Comm_size(MPI_COMM_WORLD, size);
}

int finalize() {
  return MPI_Finalize();
}

int abort_job(int status) {
  return MPI_Abort(MPI_COMM_WORLD, status);
}

int probe(int source, int tag, int blocking, int data, int* arrived, int* found_source,
          int* found_tag, int* count) {
  MPI_Status status;
  *arrived = 1;
  const int error =
      blocking != 0
          ? MPI_Probe(any_source(source), any_tag(tag), MPI_COMM_WORLD, &status)
          : MPI_Iprobe(any_source(source), any_tag(tag), MPI_COMM_WORLD, arrived, &status);
  if (error != MPI_SUCCESS || *arrived == 0) return error;
  *found_source = status.MPI_SOURCE;
  *found_tag = status.MPI_TAG;
  return MPI_Get_count(&status, datatype(data), count);
}

int receive(void* buffer, int count, int data, int source, int tag) {
  return MPI_Recv(buffer, count, datatype(data), source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
}

int send(const void* buffer, int count, int data, int destination, int tag) {
  return MPI_Send(buffer, count, datatype(data), destination, tag, MPI_COMM_WORLD);
}

MPI_Request g_broadcast = MPI_REQUEST_NULL;

int start_broadcast(int* value) {
  return MPI_Ibcast(value, 1, MPI_INT, 0, MPI_COMM_WORLD, &g_broadcast);
}

int test_broadcast(int* done) {
  return MPI_Test(&g_broadcast, done, MPI_STATUS_IGNORE);
}

constexpr PopsimMpiCalls kCalls{popsim::kPopsimMpiCallsVersion,
                                init,
                                finalize,
                                abort_job,
                                probe,
                                receive,
                                send,
                                start_broadcast,
                                test_broadcast};

}  // namespace

extern "C" __attribute__((visibility("default"))) const PopsimMpiCalls* popsim_mpi_calls(
    int caller_version) {
  return caller_version == popsim::kPopsimMpiCallsVersion ? &kCalls : nullptr;
}
