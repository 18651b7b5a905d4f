#include <string>

#include "popsim/core/error.hpp"
#include "popsim/ensemble/ensemble.hpp"

namespace popsim {

std::vector<ReplicateTask> missing_tasks(const std::vector<EnsembleRequest>& requests,
                                         const std::vector<ReplicateStore>& stores) {
  std::vector<ReplicateTask> tasks;
  for (std::size_t e = 0; e < requests.size(); ++e)
    for (int r = 0; r < requests[e].replicates; ++r)
      if (!stores[e].has(r)) tasks.push_back({static_cast<int>(e), r});
  return tasks;
}

BatchResult start_batch(const std::vector<EnsembleRequest>& requests,
                        const std::vector<ReplicateRecord>& finished) {
  BatchResult result;
  for (const EnsembleRequest& request : requests) result.stores.emplace_back(request.replicates);
  result.events.assign(requests.size(), 0);
  for (const ReplicateRecord& record : finished) {
    const auto e = static_cast<std::size_t>(record.ensemble);
    if (record.ensemble < 0 || e >= requests.size() || record.replicate < 0 ||
        record.replicate >= requests[e].replicates)
      throw RuntimeFailure("checkpoint: replicate " + std::to_string(record.replicate) +
                           " of ensemble " + std::to_string(record.ensemble) +
                           " is not part of this run");
    if (result.stores[e].has(record.replicate)) continue;
    result.stores[e].put(record.replicate, record.path);
    result.events[e] += record.events;
  }
  return result;
}

}  // namespace popsim
