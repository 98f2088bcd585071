// Empty on purpose: cmake/layers.cmake links a whole layer archive into a
// shared object around this file to prove the layer's declared dependencies
// resolve every symbol it uses.
