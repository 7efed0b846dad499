// libsystemc refers to sc_main from its own main(). EDFLOW-VP's programs
// have their own main() (the command line, GoogleTest) and start the kernel
// themselves, so this sc_main only satisfies the linker and is never run.
#include <cstdio>

extern "C" int sc_main(int, char**) {
  std::fprintf(stderr, "sc_main is not used by EDFLOW-VP\n");
  return 1;
}
