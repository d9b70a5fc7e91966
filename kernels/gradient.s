	REG	$HI
	REG	$LO
	REG	$zero
	REG	$at
	REG	$1
	REG	$2
	REG	$3
	REG	$4
	REG	$5
	REG	$6
	REG	$7
	REG	$8
	REG	$9
	REG	$10
	REG	$11
	REG	$12
	REG	$13
	REG	$14
	REG	$15
	REG	$16
	REG	$17
	REG	$18
	REG	$19
	REG	$20
	REG	$21
	REG	$22
	REG	$23
	REG	$24
	REG	$25
	REG	$26
	REG	$27
	REG	$gp
	REG	$sp
	REG	$fp
	REG	$ra
	REG	$f0
	REG	$f1
	REG	$f2
	REG	$f3
	REG	$f4
	REG	$f5
	REG	$f6
	REG	$f7
	REG	$f8
	REG	$f9
	REG	$f10
	REG	$f11
	REG	$f12
	REG	$f13
	REG	$f14
	REG	$f15
	REG	$f16
	REG	$f17
	REG	$f18
	REG	$f19
	REG	$f20
	REG	$f21
	REG	$f22
	REG	$f23
	REG	$f24
	REG	$f25
	REG	$f26
	REG	$f27
	REG	$f28
	REG	$f29
	REG	$f30
	REG	$f31
	REG	$fcc0
.TRaX_START_PREAMBLE:
	xor_m	$zero, $zero, $zero
	xor_m	$gp, $gp, $gp
	LOADIMM	$sp, 8192
	bal	$ra, .TRaX_INIT
	nop
.start:
	bal	$ra, main
	nop
	HALT
	.file	1 "kernels/gradient.c"
	.file	2 "runtime/trax.h"
	#@inline	1 GetXRes 1 7 16 0
	#@inline	2 GetYRes 1 8 16 0
	#@inline	3 GetInvXRes 1 10 19 0
	#@inline	4 GetFrameBuffer 1 9 14 0
	#@inline	5 GetInvYRes 1 11 19 0
main:
trax_main:
.trax_main.0:
	.loc	1 13 20
	ATOMIC_INC	$9, $zero
	.loc	2 84 42	#@in 1
	LOAD	$f0, $zero, 1
	.loc	2 85 42	#@in 2
	LOAD	$f4, $zero, 4
	.loc	2 86 47	#@in 3
	LOAD	$f1, $zero, 2
	.loc	2 88 49	#@in 4
	LOAD	$5, $zero, 7
	.loc	2 87 47	#@in 5
	LOAD	$3, $zero, 5
	.loc	1 13 40
	mul	$26, $f0, $f4
	.loc	1 19 9
	LOADIMM	$2, 1048576000
	.loc	1 13 40
	slt	$f10, $9, $26
	beqz	$f10, .trax_main.6
	LOADIMM	$f3, 3
.trax_main.3:
	.loc	1 14 17
	div	$zero, $9, $f0
	mul	$f8, $9, $f3
	.loc	1 16 20
	addu	$f2, $5, $f8
	.loc	1 14 17
	mfhi	$f14
	.loc	1 15 17
	mflo	$f8
	.loc	1 17 16
	cvt_s_w	$f14, $f14
	mul_s	$f11, $f14, $f1
	.loc	1 18 16
	cvt_s_w	$f9, $f8
	mul_s	$f9, $f9, $3
	.loc	1 17 9
	STORE	$f2, $f11, 0
	.loc	1 18 9
	STORE	$f2, $f9, 1
	.loc	1 19 9
	STORE	$f2, $2, 2
	.loc	1 13 59
	ATOMIC_INC	$9, $zero
	.loc	1 13 40
	slt	$f10, $9, $26
	bnez	$f10, .trax_main.3
	nop
.trax_main.6:
	jr	$ra
	nop
.TRaX_INIT:
