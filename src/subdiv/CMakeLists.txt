# OpenSubdiv refinement (being written)
