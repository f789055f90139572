#include "methods/api/active_searcher.h"

#include <set>

namespace perceptbench {

Status CheckSearchTask(const std::string& method, const SearchTask& task) {
  const std::string context = method + ": ";
  if (task.knowledge.rooms.empty()) return InvalidInput(context + "the building knowledge has no rooms");
  std::set<int> ids;
  for (const SearchRoom& room : task.knowledge.rooms) {
    if (!ids.insert(room.id).second) return InvalidInput(context + "duplicate room id " + std::to_string(room.id));
  }
  for (const auto& [a, b] : task.knowledge.connections) {
    if (ids.count(a) == 0 || ids.count(b) == 0) {
      return InvalidInput(context + "connection " + std::to_string(a) + " - " + std::to_string(b) +
                          " names an unknown room");
    }
  }
  if (task.target_class.empty()) return InvalidInput(context + "empty target class");
  return Status::Ok();
}

}  // namespace perceptbench
