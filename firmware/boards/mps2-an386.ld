/* firmware/boards/mps2-an386.ld: QEMU's mps2-an386 (Cortex-M4F, single-precision FPU). Code in ZBT SSRAM1 at 0x0
   (4 MB; QEMU loads the ELF there), data and stack in ZBT SSRAM2/3 at 0x20000000 (4 MB). */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 4M
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 4M
}
__stack_size = 16K;
INCLUDE sections.ld
