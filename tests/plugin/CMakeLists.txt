# plugin tests (being written)
