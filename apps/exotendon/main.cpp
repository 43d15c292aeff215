// exotendon command-line program (work in progress).
#include <iostream>
int main() {
    std::cout << "exotendon\n";
    return 0;
}
