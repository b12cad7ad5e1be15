// python3, as an executable built under ThreadSanitizer (python/CMakeLists.txt, IMPCTL_TSAN):
// Python's own main, so that `impctl_tsan_python -m pytest ...` is `python3 -m pytest ...`.
#include <Python.h>

int main(int argc, char** argv) { return Py_BytesMain(argc, argv); }
