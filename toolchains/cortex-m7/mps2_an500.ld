/* Memory map of the board the image runs on: ARM MPS2 with the AN500 FPGA image
   (Cortex-M7), which qemu-system-arm emulates as `-M mps2-an500`. 4 MiB SSRAM at 0
   holds code (the vector table at 0 is where the core fetches SP and PC on reset),
   SSRAM at 0x20000000 holds data, bss and the stack. A production board (STM32H7:
   flash at 0x08000000, DTCM at 0x20000000) needs only these two lines changed. */
ENTRY(Reset_Handler)

MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 1M
}

/* The stack grows down from the top of RAM; at least this much must stay free. */
_min_stack_size = 16K;
_estack = ORIGIN(RAM) + LENGTH(RAM);

SECTIONS
{
  .isr_vector : { KEEP(*(.isr_vector)) } > CODE

  .text : ALIGN(4)
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > CODE

  /* Unwind tables: empty with -fno-exceptions, kept for libgcc's references. */
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > CODE
  .ARM.exidx : { __exidx_start = .; *(.ARM.exidx* .gnu.linkonce.armexidx.*) __exidx_end = .; } > CODE

  /* Static constructors, run by Reset_Handler before main. */
  .init_array : ALIGN(4)
  {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > CODE

  .data : ALIGN(4)
  {
    _sdata = .;
    *(.data .data.*)
    . = ALIGN(4);
    _edata = .;
  } > RAM AT > CODE
  _sidata = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(4)
  {
    _sbss = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(8);
    _ebss = .;
  } > RAM

  ASSERT(_ebss + _min_stack_size <= _estack, "RAM overflow: less than _min_stack_size left for the stack")

  /DISCARD/ : { *(.ARM.attributes.discard) }
}
