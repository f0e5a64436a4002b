/* QEMU's mps2-an386 (ARM's AN386 image for the MPS2 board): 4 MiB of SSRAM at 0 holds the
   code, 4 MiB at 0x20000000 the data and the stack. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4M
  RAM : ORIGIN = 0x20000000, LENGTH = 4M
}
