// lib/io of the bad tree
