// A console script: keystrokes for the firmware console at simulated
// times, so a scenario can say "at 200 ms set the area event count
// threshold to 1000". Each line is
//     at <number> <us|ms|s> <action>
// with an action either raw keys or a named console command that expands
// to the keys a user would type at the A.5 menu (Fig. A.12):
//     keys "j1000\r"            raw bytes (escapes \r \n \t \\ \")
//     set k 1000                j1000<CR>   (also: sfast_threshold s, target n,
//                                            events_per_packet w, sd_file x)
//     toggle abmof_mode         g           (also: sfast_output q, feedback l,
//                                            verbose v, play_mode b)
//     cycle display_mode        d
//     show event_rate           e           (also: k i, feedback k, target m,
//                                            corner_ratio o, sfast_threshold r,
//                                            sfast_area_threshold t, play_mode a,
//                                            display_mode c, events_per_packet u,
//                                            menu h)
//     reset max_event_rate      f           (also: max_corner_ratio p)
// '#' starts a comment. Errors name the file and line.
#pragma once
#include <string>
#include <vector>

#include "sim/time.h"

namespace edflow::davis {

struct ScriptEntry {
  sim::Tick at = 0;  // when the first byte arrives at the UART
  std::string keys;  // the bytes typed
  std::string text;  // the line as written (for reports)
  int line = 0;
};

std::vector<ScriptEntry> parse_console_script(const std::string& text,
                                              const std::string& origin = "script");
std::vector<ScriptEntry> load_console_script(const std::string& path);

}  // namespace edflow::davis
