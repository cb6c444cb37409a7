#include "daemon/service/naming.hpp"

namespace motion::daemon {

Naming make_naming(const config::Config& config) {
  Naming n;
  for (const auto& g : config.groups) {
    n.groups.push_back(g.name);
    n.group_axes.push_back(g.axes);
  }
  for (const auto& b : config.buses) {
    n.buses.push_back(b.name);
    n.bus_axes.push_back(b.axes);
  }
  return n;
}

}  // namespace motion::daemon
