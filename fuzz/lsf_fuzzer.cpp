// Fuzz target: any bytes as a packed light field (.lsf). The header and metadata validation must
// end in a clean Error or a valid description; a valid one is loaded (mapped) and its last byte
// read, so that an accepted header that lies about the file's size is caught by ASan.
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/lsf.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace lf = lightshop::lightfield;
  // An in-memory regular file: no disk traffic, and the path form the library opens.
  static int fd = ::memfd_create("fuzz.lsf", 0);
  if (fd < 0 || ::ftruncate(fd, 0) != 0 || ::pwrite(fd, data, size, 0) != static_cast<ssize_t>(size))
    return 0;
  const std::string path = "/proc/self/fd/" + std::to_string(fd);
  try {
    lf::LsfInfo info = lf::read_lsf_info(path);
    lf::LightField field = lf::load_lsf(path);
    volatile std::byte last = field.payload()[field.payload().size() - 1];
    (void)last;
    (void)info;
  } catch (const lf::Error&) {
  }
  return 0;
}
