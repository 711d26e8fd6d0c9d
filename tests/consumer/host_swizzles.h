// Host code that names glm's colour and texture-coordinate members, next to Dermis's headers.
#pragma once

namespace consumer {

// True when `.r/.g/.b/.a` and `.s/.t` read back what was stored, on glm vectors and on Dermis's own structs.
bool hostSwizzlesWork();

}  // namespace consumer
