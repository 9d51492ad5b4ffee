// The geometry stage's access to Gmsh, shared by the volume mesher (mesher.cpp) and the true
// surface (cad_surface.cpp): one session at a time, Gmsh's exceptions turned into cdem's.
#pragma once
#include <mutex>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/vec3.hpp"

namespace cdem {

// The one Gmsh session of the process. Gmsh keeps global state and, after an exception inside
// it, stays "busy" and silently ignores every later call until finalised: so each session
// initialises it and finalises it, whatever happens in between. gmsh::initialize also sets the
// calling thread's OpenMP thread count to 1 and the locale from the environment: both restored.
class GmshSession {
 public:
  GmshSession();
  ~GmshSession() { close(); }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

 private:
  static std::mutex& mutex();
  void close() noexcept;

  std::lock_guard<std::mutex> lock_;
  int omp_threads_;
  int omp_dynamic_;
  std::string locale_;
  bool initialized_ = false;
};

// Runs f, turning what Gmsh throws (a std::string in Gmsh 4.8) into InputError (a user file)
// or RunError (a built-in shape: Gmsh failed on a geometry it should handle).
template <class F>
auto gmsh_call(const std::string& source, bool user_input, const char* what, F&& f) -> decltype(f()) {
  auto fail = [&](const std::string& message) {
    const std::string text = fmt::format("{}: Gmsh failed while {}: {}", source, what, message);
    if (user_input) throw InputError(text + " (fix the file, or open it in Gmsh to see where it fails)");
    throw RunError(text);
  };
  try {
    return f();
  } catch (const std::string& message) {
    fail(message);
  } catch (const char* message) {
    fail(message);
  }
  throw RunError("unreachable");  // fail() always throws
}

// The options of every meshing (one thread, fixed seed, linear simplices, no size from curvature:
// the true surface sets its sizes itself), set after any file is read so that they override its own.
void set_mesh_options();

// The nodes that `element_nodes` (Gmsh node tags, of the current model's mesh) refer to,
// renumbered densely from 0 in tag order; `element_nodes` is rewritten in those indices. Throws
// InputError naming `source` for a tag the model does not define or more than 2^32 - 1 nodes.
std::vector<Vec3> renumber_nodes(std::vector<std::size_t>& element_nodes, const std::string& source);

}  // namespace cdem
