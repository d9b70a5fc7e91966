# gradient.s: the first TRaX program, written by hand.
# Every thread fetches pixel numbers with ATOMIC_INC on global register 0 until the image is
# done, and writes red = x / width, green = y / height, blue = 0.
# Run: traxsim kernels/handwritten/gradient.s --no-scene --width 64 --height 64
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
main:
	LOAD	$8, $zero, 7		# framebuffer start (word address)
	LOAD	$9, $zero, 1		# width
	LOAD	$10, $zero, 4		# height
	mul	$11, $9, $10		# pixels
	mtc1	$9, $f2
	cvt_s_w	$f2, $f2		# (float) width
	mtc1	$10, $f3
	cvt_s_w	$f3, $f3		# (float) height
$NEXT:
	ATOMIC_INC	$12, $zero	# pixel = g0++
	slt	$13, $12, $11
	beqz	$13, $DONE
	nop
	div	$zero, $12, $9		# LO = y, HI = x
	mflo	$14
	mfhi	$15
	mtc1	$15, $f4
	cvt_s_w	$f4, $f4
	div_s	$f4, $f4, $f2		# red
	mtc1	$14, $f5
	cvt_s_w	$f5, $f5
	div_s	$f5, $f5, $f3		# green
	sll	$16, $12, 1
	addu	$16, $16, $12
	addu	$16, $16, $8		# fb + 3 * pixel
	STORE	$16, $f4, 0
	STORE	$16, $f5, 1
	j	$NEXT
	STORE	$16, $zero, 2		# (delay slot) blue = 0.0
$DONE:
	jr	$ra
	nop
.TRaX_INIT:
