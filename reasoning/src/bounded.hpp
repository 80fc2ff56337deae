#pragma once
// Appending to a history that keeps only its most recent entries (the scene's action
// events, the activities taken): a session that runs all day holds a bounded amount.
#include <cstddef>
#include <utility>
#include <vector>

namespace werkbank::reasoning::detail {

// Appends `value`, first dropping the oldest entries so that at most `limit` (>= 1) remain.
template <typename T>
void push_bounded(std::vector<T>& history, T value, std::size_t limit) {
  if (history.size() >= limit)
    history.erase(history.begin(),
                  history.begin() + static_cast<std::ptrdiff_t>(history.size() - limit + 1));
  history.push_back(std::move(value));
}

}  // namespace werkbank::reasoning::detail
