/* firmware/boards/microbit.ld: QEMU's microbit (nRF51822, Cortex-M0): flash 256 KB at 0x0,
   RAM 16 KB at 0x20000000. The tables and the code must fit the flash; .data + .bss + stack the
   16 KB (the stack gets at least 8 KB). */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 256K
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 16K
}
__stack_size = 8K;
INCLUDE sections.ld
