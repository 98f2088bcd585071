#include "commands.hpp"

int main(int argc, char** argv) { return stwo::cli::run(argc, argv); }
