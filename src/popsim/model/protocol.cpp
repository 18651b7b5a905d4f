#include "popsim/model/protocol.hpp"

#include "popsim/core/registry.hpp"

namespace popsim {

std::string protocol_names() {
  return alternative_names<ProtocolModel>();
}

std::optional<Protocol> protocol_named(std::string_view kind) {
  if (auto model = alternative_named<ProtocolModel>(kind)) return Protocol(std::move(*model));
  return std::nullopt;
}

}  // namespace popsim
