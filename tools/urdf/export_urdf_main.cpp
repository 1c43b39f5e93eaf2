// export-urdf: the pinned single-support robot as URDF on standard output.
#include <iostream>

#include "common/cli_args.h"
#include "model/robot_parameters.h"
#include "urdf/urdf_writer.h"

int main(int argc, char** argv) {
  using biped::cli::Args;
  Args args(
      {{"payload-kg", true, "payload mass at the hand (default 0)", "KG"}, {"help", false, "show this help", ""}});
  const char* summary =
      "Writes a URDF of the pinned single-support robot (fixed base at the stance toe, 7 revolute\n"
      "joints about y, z up, x forward, payload as its own link) to standard output.";
  double payload = 0.0;
  if (!args.parse(argc, argv) || !args.number("payload-kg", 0.0, payload)) {
    std::cerr << "export-urdf: " << args.error() << "\n";
    return biped::cli::kExitUsage;
  }
  if (args.has("help")) {
    std::cout << args.usage("export-urdf", summary);
    return 0;
  }
  if (payload < 0.0) {
    std::cerr << "export-urdf: --payload-kg must be >= 0, got " << payload << "\n";
    return biped::cli::kExitUsage;
  }
  biped::urdf::writeUrdf(std::cout, payload);
  std::cout.flush();  // a full disk or a closed pipe shows at the flush
  if (!std::cout) {
    std::cerr << "export-urdf: writing the URDF to stdout failed\n";
    return 1;
  }
  return 0;
}
