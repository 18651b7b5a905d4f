#include "popsim/model/population.hpp"

namespace popsim {

Layout::Layout(const std::vector<Index>& sizes) {
  for (std::size_t p = 0; p < sizes.size(); ++p) {
    const Index size = sizes[p];
    blocks_.push_back({strategies_, size});
    owner_.insert(owner_.end(), static_cast<std::size_t>(std::max<Index>(size, 0)),
                  static_cast<int>(p));
    strategies_ += std::max<Index>(size, 0);
  }
}

}  // namespace popsim
