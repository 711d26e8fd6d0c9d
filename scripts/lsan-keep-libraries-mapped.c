// LD_PRELOAD'ed into the ASan run (scripts/test-sanitizers.sh builds it, without sanitizers): dlclose keeps
// every library mapped. LeakSanitizer checks at exit; by then libglvnd has dlclose'd Mesa's EGL/GLX vendor
// libraries and DRI driver, and the Vulkan loader lavapipe and the validation layer. Frames in unmapped code
// print as "<unknown module>", which no suppression can name, and the unmapped globals are no longer scanned,
// so whatever a driver keeps only in a global reads as leaked. Keeping them mapped fixes both.
//
// Why a dlclose that does nothing rather than preloading the libraries themselves: preloading needs the list
// of every library some loader may dlopen, and the Vulkan validation layer exports vkGetInstanceProcAddr and
// friends, so preloading it would put the layer in front of the loader for the test's own calls. A no-op
// dlclose changes no symbol lookup; a library's destructors run at exit instead of at dlclose, as with
// RTLD_NODELETE.
//
// It is the only preload; libasan is not preloaded, because everything a test starts inherits LD_PRELOAD and
// programs not built with ASan (bash, xvfb-run, Xvfb, python) would run LeakSanitizer on themselves: bash
// never frees, so xvfb-run's subshells exit 23 and the view test fails. ASan's check that its runtime comes
// first in the library list is therefore off (verify_asan_link_order=0): this library defines dlclose only,
// so malloc and every other interceptor still resolve to libasan, and libasan's own dlclose interceptor only
// forwards.

int dlclose(void* handle);

int dlclose(void* handle) {
  (void)handle;
  return 0;  // success: the library stays loaded until the process exits
}
