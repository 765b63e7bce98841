/* firmware/boards/sections.ld: the sections of the test programs, included by each board's
   script after its MEMORY (regions FLASH and RAM) and __stack_size. Vector table at the start of
   FLASH (address 0: where the Cortex-M reads it at reset); code and constants (the compile-time
   tables) in FLASH; .data loaded in FLASH and copied to RAM by the reset handler; .bss zeroed;
   no heap; the stack at the top of RAM. */
ENTRY(reset_handler)

SECTIONS
{
  .isr_vector : { KEEP(*(.isr_vector)) } > FLASH
  .text : {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH
  /* Unwind tables: there should be none (-fno-exceptions); the symbol test checks */
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

  .data : ALIGN(4) {
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);
  .bss (NOLOAD) : ALIGN(4) {
    __bss_start = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM

  __stack_top = ORIGIN(RAM) + LENGTH(RAM);
  __stack_limit = __stack_top - __stack_size;
  ASSERT(__bss_end <= __stack_limit, "RAM: .data + .bss leave less than __stack_size for the stack")

  /DISCARD/ : { *(.comment) *(.ARM.attributes) }
}
