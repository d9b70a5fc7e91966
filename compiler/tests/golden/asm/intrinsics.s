	.file	1 "tests/golden/asm/intrinsics.c"
	.file	2 "../runtime/trax.h"
	#@inline	1 GetFrameBuffer 1 9 14 0
main:
trax_main:
.trax_main.0:
	.loc	1 10 18
	ATOMIC_INC	$9, $zero
	.loc	2 88 49	#@in 1
	LOAD	$24, $zero, 7
	.loc	1 10 36
	slti	$f6, $9, 16
	beqz	$f6, .trax_main.6
	LOADIMM	$f3, 3
.trax_main.3:
	.loc	1 11 16
	RAND	$f7
	mul	$f4, $9, $f3
	.loc	1 11 29
	addu	$f8, $24, $f4
	.loc	1 12 16
	MOV	$f9, 1
	.loc	1 12 32
	MOV	$f10, 2
	addiu	$f5, $f4, 2
	.loc	1 11 9
	STORE	$f8, $f7, 1
	.loc	1 12 16
	addu	$f9, $f9, $f10
	.loc	1 12 9
	addu	$f10, $24, $f5
	STORE	$f10, $f9, 0
	.loc	1 10 44
	ATOMIC_INC	$9, $zero
	.loc	1 10 36
	slti	$f10, $9, 16
	bnez	$f10, .trax_main.3
	nop
.trax_main.6:
	LOAD	$f12, $zero, 6
	.loc	1 16 17
	LOADIMM	$f10, 100
	.loc	1 17 5
	LOADIMM	$f8, 1
	.loc	1 14 13
	move	$at, $f12
	ATOMIC_INC	$f14, $f12
	.loc	1 15 5
	PRINT	$f14
	.loc	1 16 17
	div	$zero, $f10, $24
	mflo	$f14
	.loc	1 16 5
	PRINT	$f14
	.loc	1 17 5
	INC_RESET	$f15, $f8
	BARRIER	$f8
	.loc	1 18 17
	CLOCK	$f15
	.loc	1 18 5
	PRINT	$f15
	jr	$ra
	nop
.TRaX_INIT:
