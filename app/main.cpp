#include "cli.h"

int main(int argc, char** argv) { return fracaleido::cli::run(argc, argv); }
