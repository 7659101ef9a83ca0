// The OFX host: its property set, the OfxHost structure handed to plug-ins, fetchSuite, the
// thread pool behind the multithread suite, and the link to the program's user interface.
// One HostRuntime exists per process at a time (OFX suites are plain C functions).
#pragma once

#include <memory>
#include <mutex>
#include <string>

#include "ofx/host_ui.h"
#include "ofx/property_set.h"
#include "ofx/thread_pool.h"
#include "ofxCore.h"

namespace crackfx::host {

class HostRuntime {
 public:
  // `threads`: the CPUs plug-ins may use (multiThreadNumCPUs); at least 1.
  HostRuntime(HostUi* ui, int threads);
  ~HostRuntime();
  HostRuntime(const HostRuntime&) = delete;
  HostRuntime& operator=(const HostRuntime&) = delete;

  static HostRuntime* current();

  OfxHost* ofxHost() { return &ofxHost_; }
  PropertySet& props() { return props_; }
  const PropertySet& props() const { return props_; }
  HostUi& ui() { return *ui_; }
  ThreadPool& pool() { return pool_; }
  int threads() const { return pool_.size(); }
  // Serialises multiThread calls from different threads onto the one pool.
  std::mutex& poolMutex() { return poolMutex_; }

  // The suite, or nullptr for any name or version the host lacks.
  const void* fetchSuite(const char* name, int version) const;

  // The last error or fatal message any plug-in posted without an instance (load, describe),
  // cleared by reading it.
  void noteError(const std::string& text);
  std::string takeLastError();

 private:
  HostUi* ui_;
  PropertySet props_;
  OfxHost ofxHost_;
  ThreadPool pool_;
  std::mutex poolMutex_;
  std::mutex errorMutex_;
  std::string lastError_;
};

}  // namespace crackfx::host
