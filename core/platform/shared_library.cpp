#include "platform/shared_library.h"

#include <dlfcn.h>

namespace nesy::platform {

SharedLibrary::SharedLibrary(const char* soname) : soname_(soname) {
  handle_ = ::dlopen(soname, RTLD_NOW | RTLD_LOCAL);
  if (handle_ == nullptr) {
    const char* why = ::dlerror();
    error_ = std::string("cannot load ") + soname + ": " + (why != nullptr ? why : "unknown error");
  }
}

SharedLibrary::~SharedLibrary() {
  if (handle_ != nullptr) ::dlclose(handle_);
}

void* SharedLibrary::symbol(const char* name) {
  if (handle_ == nullptr) return nullptr;
  ::dlerror();
  void* address = ::dlsym(handle_, name);
  if (address == nullptr) error_ = soname_ + " has no symbol " + name;
  return address;
}

}  // namespace nesy::platform
