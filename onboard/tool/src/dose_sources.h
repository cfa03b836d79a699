// kestrel-tool dose-sources LOG [--json] [--max-sources N] [--sensitivity C] [--exposure S]:
// the point radiation sources of a logged flight (issue 23 §2), by onboard/dose's fit.
//   1. read the black-box log (protocol/BLACKBOX.md): the `dose` readings, the `estimator`
//      poses, the `lidar` sweeps and the header's LiDAR mount;
//   2. each reading at the estimated position at its time (linear between the two estimator
//      samples around it; none within 0.1 s: the reading is left out);
//   3. the shield map (onboard/dose/shield_map.h): every LiDAR return (veiling returns left out,
//      slam/projection.h, 10°) projected with the
//      estimated pose nearest its sweep (within 0.1 s) — what the vehicle mapped, never the
//      scenario;
//   4. fitSources (onboard/dose/source_fit.h); print each source's position, activity,
//      uncertainty, the background, the transmission per surface and the model choice, as a
//      table or (--json) one object on one line, figures not measured null.
// With --readings FILE.csv (t,x,y,z,rate) instead of LOG — the station's live estimate — the
// readings are those, and the shield map is built from --shield-points FILE.xyz (x y z a line,
// each point one return; --min-hits, --cell) or empty; steps 3-4 as above.
// Exit 0, 1 when the log or the files cannot be read (a file's error names its line) or there is
// no dose reading with a pose, 2 bad usage.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace kestrel::tool {

int runDoseSources(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
std::string doseSourcesUsage();  // generated from its options (command_line.h)

}  // namespace kestrel::tool
