#include "plugin_library.hpp"

#include <dlfcn.h>

#include <cstring>
#include <filesystem>

namespace softafford::core {
namespace {

std::string dlErrorText() {
  const char* text = dlerror();
  return text ? text : "unknown dynamic loader error";
}

std::string canonical(const std::string& path) {
  std::error_code ec;
  auto p = std::filesystem::canonical(path, ec);
  return ec ? path : p.string();
}

}  // namespace

PluginLibrary::PluginLibrary(std::string path, void* handle, const PluginDescriptor* descriptor)
    : path_(std::move(path)), handle_(handle), descriptor_(descriptor) {}

PluginLibrary::~PluginLibrary() {
  if (handle_) dlclose(handle_);
}

std::shared_ptr<PluginLibrary> PluginLibrary::open(const std::string& path) {
  dlerror();  // clear any stale error
  // RTLD_NODELETE: code and type information of a plugin stay mapped until the process ends,
  // so an exception thrown by a plugin can outlive every handle to it.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (!handle) throw PluginLoadError(path + ": cannot load plugin: " + dlErrorText());
  auto fail = [&](const std::string& why) {
    dlclose(handle);
    throw PluginLoadError(path + ": " + why);
  };

  dlerror();
  void* symbol = dlsym(handle, "softafford_plugin_v1");
  if (!symbol) {
    fail("not a SoftAfford plugin: no entry point 'softafford_plugin_v1' (" + dlErrorText() +
         "); define it with SOFTAFFORD_PLUGIN(...)");
  }
  Dl_info info{};
  if (dladdr(symbol, &info) == 0 || !info.dli_fname ||
      canonical(info.dli_fname) != canonical(path)) {
    fail(std::string("entry point 'softafford_plugin_v1' resolves to another library (") +
         (info.dli_fname ? info.dli_fname : "?") + "), not to this file");
  }
  using EntryPoint = const PluginDescriptor* (*)();
  const PluginDescriptor* descriptor = reinterpret_cast<EntryPoint>(symbol)();
  if (!descriptor) fail("entry point returned no descriptor");
  if (descriptor->abi_version != kAbiVersion) {
    fail("plugin ABI version " + std::to_string(descriptor->abi_version) +
         " does not match this softafford's ABI version " + std::to_string(kAbiVersion) +
         "; rebuild the plugin against SoftAfford SDK " + kSdkVersion);
  }
  if (descriptor->struct_size != sizeof(PluginDescriptor)) {
    fail("plugin descriptor size " + std::to_string(descriptor->struct_size) +
         " != " + std::to_string(sizeof(PluginDescriptor)) + " (built with an incompatible SDK " +
         (descriptor->sdk_version ? descriptor->sdk_version : "?") + ")");
  }
  if (!descriptor->toolchain || std::strcmp(descriptor->toolchain, SOFTAFFORD_TOOLCHAIN_TAG) != 0) {
    fail(std::string("plugin built with toolchain '") +
         (descriptor->toolchain ? descriptor->toolchain : "?") + "', this softafford with '" +
         SOFTAFFORD_TOOLCHAIN_TAG + "'");
  }
  if (!descriptor->name || !*descriptor->name) fail("plugin descriptor has no name");
  if (!isPluginKind(descriptor->kind)) {
    fail("plugin '" + std::string(descriptor->name) + "' has unknown kind " +
         std::to_string(descriptor->kind));
  }
  if (!descriptor->schema || !descriptor->create || !descriptor->destroy) {
    fail("plugin '" + std::string(descriptor->name) + "' descriptor lacks schema/create/destroy");
  }
  return std::shared_ptr<PluginLibrary>(new PluginLibrary(path, handle, descriptor));
}

}  // namespace softafford::core
