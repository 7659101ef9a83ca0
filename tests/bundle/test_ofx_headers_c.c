/* The OpenFX headers compile as C11 and pass the ABI checks (ofx_abi_checks.h). */
#include "ofx_string_checks.h"

int main(void) {
  int failures = ofxStringMismatches();
  printf("ofx headers from C: %d mismatches\n", failures);
  return failures == 0 ? 0 : 1;
}
