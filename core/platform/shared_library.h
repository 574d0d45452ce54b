#pragma once

// Libraries that only some commands need, loaded on first use instead of at every process
// start. libcurl alone brings some 30 libraries (TLS, Kerberos, LDAP, SSH) whose loading
// and relocation cost ~15 ms of CPU per start — most of `nesyplan plan`'s 20 ms budget on
// the cell's problems — although only the HTTP LLM backend ever calls it.

#include <cstring>
#include <string>

namespace nesy::platform {

class SharedLibrary {
 public:
  // Opens `soname` (e.g. "libcurl.so.4"); check loaded() and error().
  explicit SharedLibrary(const char* soname);
  ~SharedLibrary();
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;

  [[nodiscard]] bool loaded() const { return handle_ != nullptr; }
  [[nodiscard]] const std::string& error() const { return error_; }

  // Resolves `name` into the function pointer `fn`; false (and error() says which) if absent.
  template <class Function>
  bool resolve(Function*& fn, const char* name) {
    void* address = symbol(name);
    if (address == nullptr) return false;
    // dlsym returns an object pointer; POSIX guarantees it converts to a function pointer.
    static_assert(sizeof(fn) == sizeof(address));
    std::memcpy(static_cast<void*>(&fn), &address, sizeof fn);
    return true;
  }

 private:
  void* symbol(const char* name);

  void* handle_ = nullptr;
  std::string soname_;
  std::string error_;
};

}  // namespace nesy::platform
