// run/protocol.cpp — the driver of each run.protocol (see protocol.hpp).
#include "run/protocol.hpp"

namespace grangas {

const ProtocolDriver& protocol_driver(Protocol p) {
  switch (p) {
    case Protocol::Cooling:
      return cooling_protocol();
    case Protocol::Steady:
      break;
  }
  return steady_protocol();
}

}  // namespace grangas
