#include "cli/app.hpp"

int main(int argc, char** argv) {
  return orient::cli::run(argc, argv);
}
