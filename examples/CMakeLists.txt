# examples (being written)
