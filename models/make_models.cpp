// Writes the project's sample STEP models into the folder given as the only argument.
#include <iostream>

#include "geometry/messages.h"
#include "geometry/sample_models.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: geode_make_models OUTPUT_DIR\n";
    return 1;
  }
  geode::route_cad_messages(false);  // the STEP writer prints statistics on stdout otherwise
  geode::Status s = geode::write_sample_models(argv[1]);
  if (!s.ok()) {
    std::cerr << "geode_make_models: " << s.message << "\n";
    return geode::exit_code(s);
  }
  return 0;
}
