// The WebAssembly module's exports (embind): the facade's functions, JSON text
// in and out (facade.hpp). web/worker.js calls them.
#include <emscripten/bind.h>

#include "facade.hpp"

EMSCRIPTEN_BINDINGS(adrc_web) {
  emscripten::function("version", &adrc::web::version);
  emscripten::function("describe", &adrc::web::describe);
  emscripten::function("controls", &adrc::web::controls);
  emscripten::function("evaluate", &adrc::web::evaluate);
  emscripten::function("emit_header", &adrc::web::emit_header);
  emscripten::function("read_table", &adrc::web::read_table);
}
