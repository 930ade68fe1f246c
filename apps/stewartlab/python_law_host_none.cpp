// A command built without the Python bindings loads no Python law file: the law registry
// refuses one saying that this program does not embed Python (laws/law_libraries.cpp).
#include "python_law_host.hpp"

namespace stewartlab::cli {

void install_python_law_loader() {}

}  // namespace stewartlab::cli
