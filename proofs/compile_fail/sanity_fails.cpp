// expect: the harness sees this failure
// Sanity check of the harness: a file that fails with a known message.
static_assert(sizeof(char) == 2, "the harness sees this failure");
int main() {}
