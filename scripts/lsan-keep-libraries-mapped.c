// LD_PRELOAD'ed into the ASan run (scripts/test-sanitizers.sh builds it, without sanitizers): dlclose keeps
// every library mapped. LeakSanitizer checks at exit; by then libglvnd has dlclose'd Mesa's EGL/GLX vendor
// libraries and DRI driver, the Vulkan loader lavapipe and the validation layer, and libX11 its locale
// modules. Frames in unmapped code print as "<unknown module>", which no suppression can name, so a Dermis
// leak could not be told from a driver's. Keeping them mapped makes every frame resolve.
//
// Why a dlclose that does nothing rather than preloading the libraries themselves: preloading needs the list
// of every library some loader may dlopen, and the Vulkan validation layer exports vkGetInstanceProcAddr and
// friends, so preloading it would put the layer in front of the loader for the test's own calls. A no-op
// dlclose changes no symbol lookup; a library's destructors run at exit instead of at dlclose, as with
// RTLD_NODELETE.
//
// libasan intercepts dlclose itself and forwards to the next definition, this one, so libasan stays first in
// LD_PRELOAD and this library after it.

int dlclose(void* handle);

int dlclose(void* handle) {
  (void)handle;
  return 0;  // success: the library stays loaded until the process exits
}
