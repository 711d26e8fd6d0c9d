// Draining OpenImageIO's error strings. OIIO keeps one error string per ImageInput/ImageOutput and one per
// thread for failures that have no object yet (open, create). Both accumulate until retrieved, so every call
// path takes them all, whether or not it reports them, to leave nothing behind for the next caller or for
// OIIO to print.
#pragma once

#include <OpenImageIO/imageio.h>

#include <string>

namespace dermis::image {

// "a; b": OIIO messages can span lines and end in a newline, which reads badly inside one dermis message.
inline std::string joinOiioMessages(std::string a, const std::string& b) {
  if (!a.empty() && !b.empty()) a += "; ";
  a += b;
  for (char& c : a)
    if (c == '\n') c = ' ';
  while (!a.empty() && a.back() == ' ') a.pop_back();
  return a;
}

// The thread's pending OIIO error, cleared.
inline std::string takeOiioError() {
  return joinOiioMessages(OIIO::geterror(true), "");
}

// The object's pending error followed by the thread's, both cleared.
template <class OiioObject>
std::string takeOiioError(const OiioObject& object) {
  return joinOiioMessages(object.geterror(true), OIIO::geterror(true));
}

}  // namespace dermis::image
