C=======================================================================
C  TERM.F -- INDEPENDENT FORTRAN 77 TRANSCRIPTION OF PROGRAM TERM,
C  APPENDIX A ("PROGRAM LISTING") OF THE 1988 THESIS IN
C  SHARED/SEED/TERM-THESIS.TXT: PROGRAM MAIN, SUBROUTINES RK4SYS,
C  FUNCT, RAILF1, RAILR1, RAILF2, RAILR2, GAUSS, RAN.
C
C  THE OCR TEXT WAS REPAIRED EXACTLY AS TABULATED IN
C  SHARED/NOTES/TERM-LISTING.MD ("OCR REPAIRS"); NOTHING ELSE OF THE
C  LISTING'S ARITHMETIC WAS CHANGED (LITERALS WITHOUT A D EXPONENT
C  ARE STILL REAL*4 LITERALS, PARENTHESES AND TERM ORDER AS PRINTED).
C  PURPOSE: BIT-FOR-BIT CROSS-CHECK OF THE C++ PORT.
C  BUILD:  gfortran -std=legacy -O2 -ffp-contract=off -o termf term.f
C  RUN:    printf '7.0 1.0D-4 5.0 100 1\n' | ./termf
C          STDIN: VEL, H, XT, NFACT, ISTUCK (ISTUCK=0: CSUSV1 = CSUSV2
C          = C0 = 0, DAMPERS OFF; ISTUCK=1: LISTING'S VALUES).
C  OUTPUT: YMAX.txt (56 LINES I, YMAX(I), TMAX(I)) AND HIST.txt (ONE
C          LINE EVERY NFACT STEPS: XTNEW, Y(1..56), 8 RAIL DISPL.,
C          8 WHEEL/RAIL FORCES, 4 SIDEBEARER FORCES) REPLACE THE
C          LISTING'S OUTPUT FILES.
C
C  JUDGMENT CALLS NOT COVERED BY THE NOTES:
C  J1. RAN: THE LISTING'S XX=(PI+SEED)**5 IS WRITTEN OUT AS
C      T=PI+SEED, T2=T*T, T4=T2*T2, XX=T4*T (THE NOTES' CONVENTION).
C      GFORTRAN 12 AT -O2 DOES NOT EXPAND **5 THAT WAY: IT COMPUTES
C      T2=T*T, T3=T*T2, XX=T3*T2 (AT -O0 IT CALLS __POWIDF2, WHICH
C      GIVES T*T4).  THE TWO ORDERS GIVE DIFFERENT SEEDS FROM THE
C      3RD CALL ON, SO THE LITERAL **5 WOULD NOT MATCH THE CONVENTION
C      UNDER THE PRESCRIBED -O2 BUILD.
C  J2. THE FOUR PROMPTED READS ARE ONE LIST-DIRECTED READ(5,*) OF
C      VEL, H, XT, NFACT, ISTUCK (SEPARATE READS WOULD EACH START A
C      NEW RECORD AND FAIL ON ONE-LINE INPUT).  ISTUCK .NE. 0 KEEPS
C      THE LISTING'S DAMPER VALUES.
C  J3. SAVE STATEMENTS ADDED: A PLAIN SAVE IN FUNCT (GRAV IS SET ONLY
C      IN THE X .EQ. X0 BLOCK AND USED ON EVERY LATER CALL) AND IN
C      EACH RAIL COPY.  GAUSS AND RAN NEED NONE (RAN'S IT STAYS 0, SO
C      PI IS RECOMPUTED ON EVERY CALL, AS PRINTED).
C  J4. THE LEADING 'C' ON THE INIT-BLOCK LINES OF RAILF1, RAILR1 AND
C      RAILR2 (NOT ONLY RAILF2) IS TAKEN AS OCR MARGIN: THOSE LINES
C      ARE CODE.  THE LABEL 100 PRINTED ON THE WRITE IN RAILF1 IS PUT
C      ON THE FORMAT (AS IN RAILR1); RAILR2'S FORMAT LOST A QUOTE
C      ('ITRACK = ,I2,...) AND IS RESTORED AS IN THE OTHER COPIES.
C  J5. E35 IS WRITTEN FROM RAILF1'S PRINTED TEXT WITH ITS SURPLUS ')'
C      AFTER (OMEGR-OMEGS) AND AFTER (OMEGS-OMEGR) REMOVED, I.E.
C      -OMEGC*(1.-EXP(-OMEGS*DT))/(OMEGS*(OMEGR-OMEGS)*(OMEGC-OMEGS))
C      (PRODUCT LEFT TO RIGHT), WHICH IS THE NOTES' FORMULA.
C  J6. "REAL*8 SEED" (GAUSS) AND "REAL*8 SEED,PI,XX" (RAN), PRINTED
C      WITH A LEADING C, ARE KEPT AS CODE (NO EFFECT UNDER IMPLICIT
C      REAL*8).
C  J7. THE SECOND-TRUCK WHEEL/RAIL FORCES ARE PUT IN A NEW
C      COMMON/PRINT5/ FOR OUTPUT.  FORMATS 101-104 AND THE WRITES TO
C      UNITS 1,2,3,4,7,8,9 ARE REPLACED BY THE HIST.txt WRITE; THE
C      PROGRESS WRITE IS COMMENTED OUT (ITS COUNTERS ARE KEPT).  THE
C      PROMPTS AND 'BEGINNING EXECUTION'/'PROGRAM FINISHED!' STAY.
C      HIST.txt: FORMAT(ES25.17E3,76(1X,ES25.17E3)), 77 VALUES A LINE,
C      UNIT 71 WITH RECL=4000; YMAX.txt ON UNIT 10 AS IN THE LISTING.
C      THE RAIL ROUTINES' LONG HEADER COMMENTS ARE ABRIDGED.
C  J8. RK4SYS MAY CHANGE H THROUGH ITS ARGUMENT (IF X+H .GT. XT),
C      AS PRINTED; WITH XT = XNEW + H THIS NEVER FIRES.
C  J9. (FACT, NOT A CHOICE) GFORTRAN EXPANDS THE OTHER INTEGER POWERS
C      AS X**2 = X*X, X**3 = (X*X)*X, X**4 = (X*X)*(X*X), AT -O0 AND
C      -O2 ALIKE (E.G. PI**4, LRATIO**4, LCAR**3 IN STIFF).  THIS
C      FILE GIVES BIT-IDENTICAL OUTPUT AT -O0 AND -O2.
C=======================================================================
      PROGRAM MAIN
      IMPLICIT REAL*8(A - H, O - Z)
      REAL*8 KCB, KCENL, KCENV, KRAIL
      REAL*8 KSUSL, KSUSV, KSUSCL, KSUSCV, KSUSFL, KSUSFV
      REAL*8 Y(56), Y0(56), YMAX(56), TMAX(56), COEFF(15)
      REAL*8 LCAR, LCB, LCEN, LCGB, LCGCAR, LRATIO
      REAL*8 IW, IB, ICP, ICR, IS, LW, LB, LS, MW, MB, MC, MS
      INTEGER*4 PERCEN
      COMMON/SPRING/ KCB, KCENL, KCENV, KRAIL
      COMMON/SUSPEN/ KSUSL, KSUSV, KSUSCL, KSUSCV, KSUSFL, KSUSFV
      COMMON/DAMPER/ CRAIL, CSUSV1, CSUSV2, C0
      COMMON/COULOM/ FRICTL, FRICTV
      COMMON/XLENT1/ LW, LB, LCAR, LCEN, LS, DCEN, WCAR
      COMMON/XLENT2/ LCB, LCGB, LCGCAR
      COMMON/WEIGHT/ MW, MB, MC, MS
      COMMON/XMOMNT/ IW, IB, ICR, ICP, IS
      COMMON/PROPER/ EI, GJR, LRATIO
      COMMON/CLEAR/ CCB, CSLC, CSLT, CSVC, CSVT
      COMMON/SEEDS/ SEEDF1, SEEDR1, SEEDF2, SEEDR2
      COMMON/TIME/ DT, VEL, X0
      COMMON/LAGNUM/ NUM1, NUM2, NUM3
      COMMON/TRUK1D/ ZRFR1, ZRFL1, ZRRR1, ZRRL1
      COMMON/TRUK2D/ ZRFR2, ZRFL2, ZRRR2, ZRRL2
      COMMON/TRUK1V/ ZRFR1D, ZRFL1D, ZRRR1D, ZRRL1D
      COMMON/TRUK2V/ ZRFR2D, ZRFL2D, ZRRR2D, ZRRL2D
      COMMON/COEFFS/ COEFF, STIFF, TWIST
      COMMON/REMEM1/ ZDDOT, QDDOT
      COMMON/REMEM2/ XR1OLD, XL1OLD, XR2OLD, XL2OLD
      COMMON/REMEM3/ ZR1OLD, ZL1OLD, ZR2OLD, ZL2OLD
      COMMON/PRINT1/ FWRFR1, FWRFL1, FWRRR1, FWRRL1
      COMMON/PRINT2/ FCBR1, FCBL1, FCBR2, FCBL2
      COMMON/PRINT3/ QFSR1L, QFSL1L, QFSR2L, QFSL2L
      COMMON/PRINT4/ QFSR1V, QFSL1V, QFSR2V, QFSL2V
C     ADDED (J7): SECOND-TRUCK WHEEL/RAIL FORCES FOR OUTPUT
      COMMON/PRINT5/ FWRFR2, FWRFL2, FWRRR2, FWRRL2
C
C     OUTPUT FILES (REPLACE THE LISTING'S UNITS 1-66)
      OPEN(10, FILE = 'YMAX.txt', STATUS = 'UNKNOWN')
      OPEN(71, FILE = 'HIST.txt', STATUS = 'UNKNOWN', RECL = 4000)
C
C     ***** THE SYSTEM PROPERTIES
C
      MC = 92915.D0
      MB = 619.D0
      MS = 447.D0
      MW = 1427.D0
      LCAR = 14.75D0
      WCAR = 3.50D0
      LB = 2.01D0
      LS = 1.78D0
      LW = 1.43D0
      LCEN = 11.89D0
      LRATIO = LCEN / LCAR
      DCEN = .356D0
      LCB = 1.27D0
      LCGCAR = 1.75D0
      LCGB = .12D0
      ICP = (MC * LCAR**2) / 12.D0
      ICR = (MC * WCAR**2) / 12.D0
      IB = 249.D0
      IS = 158.D0
      IW = 850.D0
      EI = 3.00D08
      GJR = 2.00D08
      CCB = .0065D0
      CSLC = .005D0
      CSLT = .005D0
C     REPAIR: PRINTED 'CSV = .05D0'
      CSVC = .05D0
      CSVT = .05D0
      KCB = 6.27D08
      KCENL = 3.71D08
      KCENV = 3.75D07
      KSUSL = 1.96D06
      KSUSV = 3.93D06
      KSUSCL = 1.46D07
      KSUSCV = 5.62D07
      KSUSFL = 1.D09
      KSUSFV = 1.D09
      KRAIL = 1.75D07
      CRAIL = 22500.D0
      CSUSV1 = 3.50D06
      CSUSV2 = 146000.D0
      C0 = 89000.D0
      FRICTL = 55000.D0
      FRICTV = 55000.D0
C
C     ***** STARTUP INFORMATION
C     ***** ALL SEED VALUES FOR RAIL INPUT PROGRAMS ARE SET TO .08786786
C
      SEEDF1 = .08786786D0
      SEEDR1 = SEEDF1
      SEEDF2 = SEEDF1
      SEEDR2 = SEEDF1
C
C     ***** INPUT SPEED (M/S), INCREMENT, RUN TIME, OUTPUT FACTOR,
C     ***** AND (ADDED) ISTUCK -- ONE LIST-DIRECTED READ (J2)
C
      WRITE(*, *) 'ENTER VEHICLE SPEED (M/S)'
      WRITE(*, *) 'ENTER INCREMENT SIZE'
      WRITE(*, *) 'ENTER RUN TIME'
      WRITE(*, *) 'ENTER OUTPUT FACTOR'
      WRITE(*, *) 'ENTER ISTUCK (0 = DAMPERS OFF, 1 = ON)'
      READ(5, *) VEL, H, XT, NFACT, ISTUCK
      IF(ISTUCK .EQ. 0) THEN
        CSUSV1 = 0.D0
        CSUSV2 = 0.D0
        C0 = 0.D0
      ENDIF
      NUMOUT = NFACT
C
      DT = H / 2.D0
      X0 = 0.D0
      XNEW = X0
      XTNEW = XNEW + H
C
C     ***** COMPUTE THE TIME LAGS BETWEEN THE FOUR RAIL INPUTS
C
      TLAG1 = (LS + LCEN) / VEL
      TLAG2 = LCEN / VEL
      TLAG3 = LS / VEL
      NUM1 = TLAG1 / DT
      NUM2 = TLAG2 / DT
      NUM3 = TLAG3 / DT
C
C     ***** PROGRESS COUNTERS (THE PROGRESS WRITE ITSELF IS REMOVED)
C
      TNUM = (XT - X0) / H
      TENPCT = TNUM / 10.D0
      PCTNUM = TENPCT
      PERCEN = 10
C
C     ***** THE INITIAL CONDITIONS FOR THE SYSTEM:
C
      Y0(1) = -.061D0
      Y0(2) = 0.D0
      Y0(3) = 0.D0
      Y0(4) = 0.D0
      Y0(5) = 0.D0
      Y0(6) = 0.D0
      Y0(7) = 0.D0
      Y0(8) = 0.D0
      Y0(9) = -.01D0
      Y0(10) = 0.D0
      Y0(11) = 0.D0
      Y0(12) = 0.D0
      Y0(13) = -.060D0
      Y0(14) = 0.D0
      Y0(15) = -.060D0
      Y0(16) = 0.D0
      Y0(17) = 0.D0
      Y0(18) = 0.D0
      Y0(19) = 0.D0
      Y0(20) = 0.D0
      Y0(21) = 0.D0
      Y0(22) = 0.D0
      Y0(23) = 0.D0
      Y0(24) = 0.D0
      Y0(25) = -.011D0
      Y0(26) = 0.D0
      Y0(27) = -.011D0
      Y0(28) = 0.D0
      Y0(29) = -.011D0
      Y0(30) = 0.D0
      Y0(31) = -.011D0
      Y0(32) = 0.D0
      Y0(33) = 0.D0
      Y0(34) = 0.D0
      Y0(35) = 0.D0
      Y0(36) = 0.D0
      Y0(37) = 0.D0
      Y0(38) = 0.D0
      Y0(39) = 0.D0
      Y0(40) = 0.D0
      Y0(41) = -.008D0
      Y0(42) = 0.D0
      Y0(43) = -.008D0
      Y0(44) = 0.D0
      Y0(45) = -.008D0
      Y0(46) = 0.D0
      Y0(47) = -.008D0
      Y0(48) = 0.D0
      Y0(49) = 0.D0
      Y0(50) = 0.D0
      Y0(51) = 0.D0
      Y0(52) = 0.D0
      Y0(53) = 0.D0
      Y0(54) = 0.D0
      Y0(55) = 0.D0
      Y0(56) = 0.D0
C
      Y(1) = Y0(1)
      Y(2) = Y0(2)
      Y(3) = Y0(3)
      Y(4) = Y0(4)
      Y(5) = Y0(5)
      Y(6) = Y0(6)
      Y(7) = Y0(7)
      Y(8) = Y0(8)
      Y(9) = Y0(9)
      Y(10) = Y0(10)
      Y(11) = Y0(11)
      Y(12) = Y0(12)
      Y(13) = Y0(13)
      Y(14) = Y0(14)
      Y(15) = Y0(15)
      Y(16) = Y0(16)
      Y(17) = Y0(17)
      Y(18) = Y0(18)
      Y(19) = Y0(19)
      Y(20) = Y0(20)
      Y(21) = Y0(21)
      Y(22) = Y0(22)
      Y(23) = Y0(23)
      Y(24) = Y0(24)
      Y(25) = Y0(25)
      Y(26) = Y0(26)
      Y(27) = Y0(27)
      Y(28) = Y0(28)
      Y(29) = Y0(29)
      Y(30) = Y0(30)
      Y(31) = Y0(31)
      Y(32) = Y0(32)
      Y(33) = Y0(33)
      Y(34) = Y0(34)
      Y(35) = Y0(35)
      Y(36) = Y0(36)
      Y(37) = Y0(37)
      Y(38) = Y0(38)
      Y(39) = Y0(39)
      Y(40) = Y0(40)
      Y(41) = Y0(41)
      Y(42) = Y0(42)
      Y(43) = Y0(43)
      Y(44) = Y0(44)
      Y(45) = Y0(45)
      Y(46) = Y0(46)
      Y(47) = Y0(47)
      Y(48) = Y0(48)
      Y(49) = Y0(49)
      Y(50) = Y0(50)
      Y(51) = Y0(51)
      Y(52) = Y0(52)
      Y(53) = Y0(53)
      Y(54) = Y0(54)
      Y(55) = Y0(55)
      Y(56) = Y0(56)
C
      NCOUNT = 0
C
   10 IF(XTNEW .LE. XT) THEN
        CALL RK4SYS(XNEW, Y, 56, XTNEW, H)
C
C     ***** THE FOLLOWING BLOCK WILL RETAIN THE MAXIMUM SYSTEM
C     ***** VALUES AND TIMES OF OCCURENCE FOR FUTURE PRINTING
C
        IF(NCOUNT .EQ. 0) THEN
          DO 200 I = 1, 56
            TMAX(I) = 0.D0
            YMAX(I) = 0.D0
  200     CONTINUE
        ENDIF
C
        DO 300 I = 1, 56
          IF(DABS((Y(I) - Y0(I))) .GE. DABS(YMAX(I))) THEN
            TMAX(I) = XTNEW
            YMAX(I) = Y(I) - Y0(I)
          ENDIF
  300   CONTINUE
C
C     ***** THE PROGRAM CONTINUES
C
        NCOUNT = NCOUNT + 1
C
        IF(NCOUNT .EQ. NUMOUT) THEN
C
C     **** Z, ZDOT: TOTAL MIDSPAN DEFLECTION AND VELOCITY
C     **** R, RDOT: TOTAL FRONT END ROLL ROTATION AND VELOCITY
C
          Z = Y(1) + Y(9)
          ZDOT = Y(2) + Y(10)
          R = Y(7) + Y(11)
          RDOT = Y(8) + Y(12)
C
C     REPLACES THE WRITES TO UNITS 1,2,3,4,7,8,9 (J7)
          WRITE(71, 105) XTNEW, (Y(I), I = 1, 56),
     2      ZRFR1, ZRFL1, ZRRR1, ZRRL1, ZRFR2, ZRFL2, ZRRR2, ZRRL2,
     3      FWRFR1, FWRFL1, FWRRR1, FWRRL1,
     4      FWRFR2, FWRFL2, FWRRR2, FWRRL2,
     5      FCBR1, FCBL1, FCBR2, FCBL2
C
          NUMOUT = NUMOUT + NFACT
        ENDIF
C
        IF(NCOUNT .GE. PCTNUM) THEN
C         WRITE(*, *) 'PERCENT OF RUN COMPLETE', PERCEN
          PERCEN = PERCEN + 10
          PCTNUM = PCTNUM + TENPCT
        ENDIF
C
        XNEW = XTNEW
        XTNEW = XNEW + H
        GOTO 10
      ELSE
        WRITE(*, *) 'PROGRAM FINISHED!'
C
        DO 400 I = 1, 56
          WRITE(10, 104) I, YMAX(I), TMAX(I)
  400   CONTINUE
C
        CLOSE(10)
        CLOSE(71)
        STOP
      ENDIF
C
  104 FORMAT(I3, 1X, ES25.17E3, 1X, ES25.17E3)
  105 FORMAT(ES25.17E3, 76(1X, ES25.17E3))
C
      END
C
C=======================================================================
C     FOURTH-ORDER RUNGE-KUTTA SYSTEM SOLVER
C=======================================================================
      SUBROUTINE RK4SYS(X, Y, N, XT, H)
      IMPLICIT REAL*8(A - H, O - Z)
      REAL*8 Y(N), V1(56), V2(56), V3(56), V4(56), YTEMP(56)
      REAL*8 KCB, KCENL, KCENV, KRAIL
      REAL*8 KSUSL, KSUSV, KSUSCL, KSUSCV, KSUSFL, KSUSFV
      REAL*8 COEFF(15)
      REAL*8 LCAR, LCB, LCEN, LCGB, LCGCAR, LRATIO
      REAL*8 IW, IB, ICP, ICR, IS, LW, LB, LS, MW, MB, MC, MS
      COMMON/SPRING/ KCB, KCENL, KCENV, KRAIL
      COMMON/SUSPEN/ KSUSL, KSUSV, KSUSCL, KSUSCV, KSUSFL, KSUSFV
      COMMON/DAMPER/ CRAIL, CSUSV1, CSUSV2, C0
      COMMON/COULOM/ FRICTL, FRICTV
      COMMON/XLENT1/ LW, LB, LCAR, LCEN, LS, DCEN, WCAR
      COMMON/XLENT2/ LCB, LCGB, LCGCAR
      COMMON/WEIGHT/ MW, MB, MC, MS
      COMMON/XMOMNT/ IW, IB, ICR, ICP, IS
      COMMON/PROPER/ EI, GJR, LRATIO
      COMMON/CLEAR/ CCB, CSLC, CSLT, CSVC, CSVT
      COMMON/SEEDS/ SEEDF1, SEEDR1, SEEDF2, SEEDR2
      COMMON/TIME/ DT, VEL, X0
      COMMON/LAGNUM/ NUM1, NUM2, NUM3
      COMMON/TRUK1D/ ZRFR1, ZRFL1, ZRRR1, ZRRL1
      COMMON/TRUK2D/ ZRFR2, ZRFL2, ZRRR2, ZRRL2
      COMMON/TRUK1V/ ZRFR1D, ZRFL1D, ZRRR1D, ZRRL1D
      COMMON/TRUK2V/ ZRFR2D, ZRFL2D, ZRRR2D, ZRRL2D
      COMMON/COEFFS/ COEFF, STIFF, TWIST
      COMMON/REMEM1/ ZDDOT, QDDOT
      COMMON/REMEM2/ XR1OLD, XL1OLD, XR2OLD, XL2OLD
      COMMON/REMEM3/ ZR1OLD, ZL1OLD, ZR2OLD, ZL2OLD
      COMMON/PRINT1/ FWRFR1, FWRFL1, FWRRR1, FWRRL1
      COMMON/PRINT2/ FCBR1, FCBL1, FCBR2, FCBL2
      COMMON/PRINT3/ QFSR1L, QFSL1L, QFSR2L, QFSL2L
      COMMON/PRINT4/ QFSR1V, QFSL1V, QFSR2V, QFSL2V
C
   10 IF(X .GE. XT) RETURN
      IF(X + H .GT. XT) H = XT - X
      NCALL = 1
      CALL FUNCT(X, Y, V1, N, NCALL)
C
      DO 100 I = 1, N
  100 YTEMP(I) = Y(I) + (H * V1(I)) / 2.D0
      XTEMP = X + (H / 2.D0)
      NCALL = 2
      CALL FUNCT(XTEMP, YTEMP, V2, N, NCALL)
C
      DO 200 I = 1, N
  200 YTEMP(I) = Y(I) + (H * V2(I)) / 2.D0
      NCALL = 3
      CALL FUNCT(XTEMP, YTEMP, V3, N, NCALL)
C
      DO 300 I = 1, N
  300 YTEMP(I) = Y(I) + (H * V3(I))
      X = X + H
      NCALL = 4
      CALL FUNCT(X, YTEMP, V4, N, NCALL)
C
C     REPAIR: STANDARD RK4 UPDATE (PRINTED WITH ONE ')' TOO MANY)
      DO 400 I = 1, N
        Y(I) = Y(I) + H * (V1(I) + 2.D0 * (V2(I) + V3(I)) + V4(I))
     2    / 6.D0
  400 CONTINUE
C
      GOTO 10
      END
C
C=======================================================================
C     EQUATIONS OF MOTION
C=======================================================================
      SUBROUTINE FUNCT(X, Y, V, N, NCALL)
      IMPLICIT REAL*8(A - H, O - Z)
      REAL*8 V(56), Y(56)
      REAL*8 KCB, KCENL, KCENV, KRAIL
      REAL*8 KSUSL, KSUSV, KSUSCL, KSUSCV, KSUSFL, KSUSFV
      REAL*8 COEFF(15)
      REAL*8 LCAR, LCB, LCEN, LCGB, LCGCAR, LRATIO
      REAL*8 IW, IB, ICP, ICR, IS, LW, LB, LS, MW, MB, MC, MS
      COMMON/SPRING/ KCB, KCENL, KCENV, KRAIL
      COMMON/SUSPEN/ KSUSL, KSUSV, KSUSCL, KSUSCV, KSUSFL, KSUSFV
      COMMON/DAMPER/ CRAIL, CSUSV1, CSUSV2, C0
      COMMON/COULOM/ FRICTL, FRICTV
      COMMON/XLENT1/ LW, LB, LCAR, LCEN, LS, DCEN, WCAR
      COMMON/XLENT2/ LCB, LCGB, LCGCAR
      COMMON/WEIGHT/ MW, MB, MC, MS
      COMMON/XMOMNT/ IW, IB, ICR, ICP, IS
      COMMON/PROPER/ EI, GJR, LRATIO
      COMMON/CLEAR/ CCB, CSLC, CSLT, CSVC, CSVT
      COMMON/SEEDS/ SEEDF1, SEEDR1, SEEDF2, SEEDR2
      COMMON/TIME/ DT, VEL, X0
      COMMON/LAGNUM/ NUM1, NUM2, NUM3
      COMMON/TRUK1D/ ZRFR1, ZRFL1, ZRRR1, ZRRL1
      COMMON/TRUK2D/ ZRFR2, ZRFL2, ZRRR2, ZRRL2
      COMMON/TRUK1V/ ZRFR1D, ZRFL1D, ZRRR1D, ZRRL1D
      COMMON/TRUK2V/ ZRFR2D, ZRFL2D, ZRRR2D, ZRRL2D
      COMMON/COEFFS/ COEFF, STIFF, TWIST
      COMMON/REMEM1/ ZDDOT, QDDOT
      COMMON/REMEM2/ XR1OLD, XL1OLD, XR2OLD, XL2OLD
      COMMON/REMEM3/ ZR1OLD, ZL1OLD, ZR2OLD, ZL2OLD
      COMMON/PRINT1/ FWRFR1, FWRFL1, FWRRR1, FWRRL1
      COMMON/PRINT2/ FCBR1, FCBL1, FCBR2, FCBL2
      COMMON/PRINT3/ QFSR1L, QFSL1L, QFSR2L, QFSL2L
      COMMON/PRINT4/ QFSR1V, QFSL1V, QFSR2V, QFSL2V
C     ADDED (J7): SECOND-TRUCK WHEEL/RAIL FORCES FOR OUTPUT
      COMMON/PRINT5/ FWRFR2, FWRFL2, FWRRR2, FWRRL2
C     ADDED (J3): GRAV (AND PI) ARE SET ONLY WHEN X .EQ. X0
      SAVE
C
C     ***** THE FOLLOWING LOOP IS EXECUTED ONLY ONCE TO INITIALIZE
C     ***** VALUES FOR THE EIGHT RAIL INPUTS IF X = X0.
C     ***** THIS LOOP ALSO INITIALIZES VALUES OF COEFFICIENTS TO
C     ***** BE USED IN THE EQUATIONS THAT FOLLOW:
C
      IF(X .EQ. X0) THEN
        DO 100 I = 1, NUM1
          CALL RAILF1(VEL, 4, DT, .77D0, 0.D0, 11.89D0, SEEDF1,
     2      ZRFL1, ZRFR1, ZFL1DD, ZFR1DD, ZRFL1D, ZRFR1D)
  100   CONTINUE
        DO 200 I = 1, NUM2
          CALL RAILR1(VEL, 4, DT, .77D0, 0.D0, 11.89D0, SEEDR1,
     2      ZRRL1, ZRRR1, ZRL1DD, ZRR1DD, ZRRL1D, ZRRR1D)
  200   CONTINUE
        DO 300 I = 1, NUM3
          CALL RAILF2(VEL, 4, DT, .77D0, 0.D0, 11.89D0, SEEDF2,
     2      ZRFL2, ZRFR2, ZFL2DD, ZFR2DD, ZRFL2D, ZRFR2D)
  300   CONTINUE
        CALL RAILR2(VEL, 4, DT, .77D0, 0.D0, 11.89D0, SEEDR2,
     2    ZRRL2, ZRRR2, ZRL2DD, ZRR2DD, ZRRL2D, ZRRR2D)
C
        GRAV = 9.8055D0
        PI = DACOS(-1.D0)
C
        COEFF(1) = 1.D0 / MC
        COEFF(2) = .4765D0 * MC
        COEFF(3) = 1.D0 / ICP
        COEFF(4) = 1.D0 / ICR
        COEFF(5) = 1.D0 / MB
        COEFF(6) = 1.D0 / IB
        COEFF(7) = 1.D0 / MS
        COEFF(8) = 1.D0 / IS
        COEFF(9) = 1.D0 / MW
        COEFF(10) = 1.D0 / IW
        COEFF(11) = (12.D0 * LRATIO**2) / ICR
        STIFF = (.4120D0 * EI * PI**4) / (LRATIO**4 * LCAR**3)
        TWIST = (GJR) / (LRATIO**2 * LCAR)
C
        ZDDOT = 0.D0
        QDDOT = 0.D0
        XR1OLD = 0.D0
        XL1OLD = 0.D0
        XR2OLD = 0.D0
        XL2OLD = 0.D0
        ZR1OLD = 0.D0
        ZL1OLD = 0.D0
        ZR2OLD = 0.D0
        ZL2OLD = 0.D0
C
        WRITE(*, *) 'BEGINNING EXECUTION'
C
      ENDIF
C
      V(1) = Y(2)
      V(3) = Y(4)
      V(5) = Y(6)
      V(7) = Y(8)
      V(9) = Y(10)
      V(11) = Y(12)
      V(13) = Y(14)
      V(15) = Y(16)
      V(17) = Y(18)
      V(19) = Y(20)
      V(21) = Y(22)
      V(23) = Y(24)
      V(25) = Y(26)
      V(27) = Y(28)
      V(29) = Y(30)
      V(31) = Y(32)
      V(33) = Y(34)
      V(35) = Y(36)
      V(37) = Y(38)
      V(39) = Y(40)
      V(41) = Y(42)
      V(43) = Y(44)
      V(45) = Y(46)
      V(47) = Y(48)
      V(49) = Y(50)
      V(51) = Y(52)
      V(53) = Y(54)
      V(55) = Y(56)
C
      IF(NCALL .EQ. 1) THEN
        GOTO 400
      ENDIF
C
      IF(NCALL .EQ. 2) THEN
        CALL RAILF1(VEL, 4, DT, .77D0, 0.D0, 11.89D0, SEEDF1,
     2    ZRFL1, ZRFR1, ZFL1DD, ZFR1DD, ZRFL1D, ZRFR1D)
        CALL RAILR1(VEL, 4, DT, .77D0, 0.D0, 11.89D0, SEEDR1,
     2    ZRRL1, ZRRR1, ZRL1DD, ZRR1DD, ZRRL1D, ZRRR1D)
        CALL RAILF2(VEL, 4, DT, .77D0, 0.D0, 11.89D0, SEEDF2,
     2    ZRFL2, ZRFR2, ZFL2DD, ZFR2DD, ZRFL2D, ZRFR2D)
        CALL RAILR2(VEL, 4, DT, .77D0, 0.D0, 11.89D0, SEEDR2,
     2    ZRRL2, ZRRR2, ZRL2DD, ZRR2DD, ZRRL2D, ZRRR2D)
        GOTO 400
      ENDIF
C
      IF(NCALL .EQ. 3) THEN
        GOTO 400
      ENDIF
C
      IF(NCALL .EQ. 4) THEN
        CALL RAILF1(VEL, 4, DT, .77D0, 0.D0, 11.89D0, SEEDF1,
     2    ZRFL1, ZRFR1, ZFL1DD, ZFR1DD, ZRFL1D, ZRFR1D)
        CALL RAILR1(VEL, 4, DT, .77D0, 0.D0, 11.89D0, SEEDR1,
     2    ZRRL1, ZRRR1, ZRL1DD, ZRR1DD, ZRRL1D, ZRRR1D)
        CALL RAILF2(VEL, 4, DT, .77D0, 0.D0, 11.89D0, SEEDF2,
     2    ZRFL2, ZRFR2, ZFL2DD, ZFR2DD, ZRFL2D, ZRFR2D)
        CALL RAILR2(VEL, 4, DT, .77D0, 0.D0, 11.89D0, SEEDR2,
     2    ZRRL2, ZRRR2, ZRL2DD, ZRR2DD, ZRRL2D, ZRRR2D)
        GOTO 400
      ENDIF
C
C     ***** FORCE CALCULATIONS
C
C     **** THE COMBINED ROLL AND TORSIONAL ROTATIONS OF THE CARBODY
C     **** INTO FRONT AND REAR ROTATIONS ROLLF AND ROLLR
C
  400 ROLLF = Y(7) + (Y(11) / 2.D0)
      ROLLR = Y(7) - (Y(11) / 2.D0)
C
C     **** VERTICAL CENTERPLATE: RELATIVE VERTICAL DISPLACEMENTS
C     **** BETWEEN CARBODY AND BOLSTERS AT THE CENTERPLATE EDGES
C
      DCER1V = ((Y(13) + ((DCEN / 2.D0) * Y(21)))
     2  - (Y(1) + ((LCEN / 2.D0) * Y(5)) + ((DCEN / 2.D0) * ROLLF)))
C
      DCEL1V = ((Y(13) - ((DCEN / 2.D0) * Y(21)))
     2  - (Y(1) + ((LCEN / 2.D0) * Y(5)) - ((DCEN / 2.D0) * ROLLF)))
C
      DCER2V = ((Y(15) + ((DCEN / 2.D0) * Y(23)))
     2  - (Y(1) - ((LCEN / 2.D0) * Y(5)) + ((DCEN / 2.D0) * ROLLR)))
C
      DCEL2V = ((Y(15) - ((DCEN / 2.D0) * Y(23)))
     2  - (Y(1) - ((LCEN / 2.D0) * Y(5)) - ((DCEN / 2.D0) * ROLLR)))
C
      IF(DCER1V .GT. 0.D0) THEN
        FCER1V = KCENV * DCER1V
      ELSE
        FCER1V = 0.D0
      ENDIF
C
      IF(DCEL1V .GT. 0.D0) THEN
        FCEL1V = KCENV * DCEL1V
      ELSE
        FCEL1V = 0.D0
      ENDIF
C
      IF(DCER2V .GT. 0.D0) THEN
        FCER2V = KCENV * DCER2V
      ELSE
        FCER2V = 0.D0
      ENDIF
C
      IF(DCEL2V .GT. 0.D0) THEN
        FCEL2V = KCENV * DCEL2V
      ELSE
        FCEL2V = 0.D0
      ENDIF
C
C     **** LATERAL CENTERPLATE FORCES (ONLY WITH VERTICAL CONTACT)
C
      DCER1L = (Y(17) + (LCGB * Y(21))) - (Y(3) - (LCGCAR * ROLLF))
      DCEL1L = (Y(17) + (LCGB * Y(21))) - (Y(3) - (LCGCAR * ROLLF))
      DCER2L = (Y(19) + (LCGB * Y(23))) - (Y(3) - (LCGCAR * ROLLR))
      DCEL2L = (Y(19) + (LCGB * Y(23))) - (Y(3) - (LCGCAR * ROLLR))
C
      IF(FCER1V .GT. 0.D0) THEN
        FCER1L = KCENL * DCER1L
      ELSE
        FCER1L = 0.D0
      ENDIF
C
      IF(FCEL1V .GT. 0.D0) THEN
        FCEL1L = KCENL * DCEL1L
      ELSE
        FCEL1L = 0.D0
      ENDIF
C
      IF(FCER2V .GT. 0.D0) THEN
        FCER2L = KCENL * DCER2L
      ELSE
        FCER2L = 0.D0
      ENDIF
C
      IF(FCEL2V .GT. 0.D0) THEN
        FCEL2L = KCENL * DCEL2L
      ELSE
        FCEL2L = 0.D0
      ENDIF
C
C     **** SIDEBEARING (CARBODY/BOLSTER CLEARANCE) SPRINGS
C     **** REPAIR: NO '/ 2' AFTER THE BOLSTER TERM (NOTES)
C
      DCBR1 = ((Y(13) + ((LCB / 2.D0) * Y(21)))
     2  - (Y(1) + ((LCEN / 2.D0) * Y(5)) + ((LCB / 2.D0) * ROLLF)))
C
      DCBL1 = ((Y(13) - ((LCB / 2.D0) * Y(21)))
     2  - (Y(1) + ((LCEN / 2.D0) * Y(5)) - ((LCB / 2.D0) * ROLLF)))
C
      DCBR2 = ((Y(15) + ((LCB / 2.D0) * Y(23)))
     2  - (Y(1) - ((LCEN / 2.D0) * Y(5)) + ((LCB / 2.D0) * ROLLR)))
C
      DCBL2 = ((Y(15) - ((LCB / 2.D0) * Y(23)))
     2  - (Y(1) - ((LCEN / 2.D0) * Y(5)) - ((LCB / 2.D0) * ROLLR)))
C
      IF(DCBR1 .GT. CCB) THEN
        FCBR1 = KCB * DCBR1
      ELSE
        FCBR1 = 0.D0
      ENDIF
C
      IF(DCBL1 .GT. CCB) THEN
        FCBL1 = KCB * DCBL1
      ELSE
        FCBL1 = 0.D0
      ENDIF
C
      IF(DCBR2 .GT. CCB) THEN
        FCBR2 = KCB * DCBR2
      ELSE
        FCBR2 = 0.D0
      ENDIF
C
      IF(DCBL2 .GT. CCB) THEN
        FCBL2 = KCB * DCBL2
      ELSE
        FCBL2 = 0.D0
      ENDIF
C
C     ***** LATERAL SUSPENSION GROUPS
C
      DBSR1L = -Y(17)
      DBSL1L = -Y(17)
      DBSR2L = -Y(19)
      DBSL2L = -Y(19)
C
      VBSR1L = -Y(18)
      VBSL1L = -Y(18)
      VBSR2L = -Y(20)
      VBSL2L = -Y(20)
C
      FSR1L = KSUSL * DBSR1L
      FSL1L = KSUSL * DBSL1L
      FSR2L = KSUSL * DBSR2L
      FSL2L = KSUSL * DBSL2L
C
      IF(DBSR1L .GT. CSLT .OR. DBSR1L .LT. -CSLC) THEN
        CFSR1L = KSUSCL * DBSR1L
      ELSE
        CFSR1L = 0.D0
      ENDIF
C
      IF(DBSL1L .GT. CSLT .OR. DBSL1L .LT. -CSLC) THEN
        CFSL1L = KSUSCL * DBSL1L
      ELSE
        CFSL1L = 0.D0
      ENDIF
C
      IF(DBSR2L .GT. CSLT .OR. DBSR2L .LT. -CSLC) THEN
        CFSR2L = KSUSCL * DBSR2L
      ELSE
        CFSR2L = 0.D0
      ENDIF
C
      IF(DBSL2L .GT. CSLT .OR. DBSL2L .LT. -CSLC) THEN
        CFSL2L = KSUSCL * DBSL2L
      ELSE
        CFSL2L = 0.D0
      ENDIF
C
C     ***** LATERAL FRICTION SPRINGS ('XOLD' MEMORIES)
C
      FTEMR1 = KSUSFL * (DBSR1L + XR1OLD)
      FTEML1 = KSUSFL * (DBSL1L + XL1OLD)
      FTEMR2 = KSUSFL * (DBSR2L + XR2OLD)
      FTEML2 = KSUSFL * (DBSL2L + XL2OLD)
C
      IF(VBSR1L .GT. 0.D0) THEN
        SINR1L = 1.D0
      ELSE
        SINR1L = -1.D0
      ENDIF
C
      IF(VBSL1L .GT. 0.D0) THEN
        SINL1L = 1.D0
      ELSE
        SINL1L = -1.D0
      ENDIF
C
      IF(VBSR2L .GT. 0.D0) THEN
        SINR2L = 1.D0
      ELSE
        SINR2L = -1.D0
      ENDIF
C
      IF(VBSL2L .GT. 0.D0) THEN
        SINL2L = 1.D0
      ELSE
        SINL2L = -1.D0
      ENDIF
C
      IF(DABS(FTEMR1) .LT. FRICTL) THEN
        XR1NEW = XR1OLD
      ELSE
        XR1NEW = ((SINR1L * FRICTL) / KSUSFL) - DBSR1L
      ENDIF
C
      QFSR1L = KSUSFL * (DBSR1L + XR1NEW)
      XR1OLD = XR1NEW
C
      IF(DABS(FTEML1) .LT. FRICTL) THEN
        XL1NEW = XL1OLD
      ELSE
        XL1NEW = ((SINL1L * FRICTL) / KSUSFL) - DBSL1L
      ENDIF
C
      QFSL1L = KSUSFL * (DBSL1L + XL1NEW)
      XL1OLD = XL1NEW
C
      IF(DABS(FTEMR2) .LT. FRICTL) THEN
        XR2NEW = XR2OLD
      ELSE
        XR2NEW = ((SINR2L * FRICTL) / KSUSFL) - DBSR2L
      ENDIF
C
      QFSR2L = KSUSFL * (DBSR2L + XR2NEW)
      XR2OLD = XR2NEW
C
      IF(DABS(FTEML2) .LT. FRICTL) THEN
        XL2NEW = XL2OLD
      ELSE
        XL2NEW = ((SINL2L * FRICTL) / KSUSFL) - DBSL2L
      ENDIF
C
      QFSL2L = KSUSFL * (DBSL2L + XL2NEW)
      XL2OLD = XL2NEW
C
C     ***** VERTICAL SUSPENSION GROUPS
C
      DBSR1V = Y(25) - (Y(13) + ((LB / 2.D0) * Y(21)))
      DBSL1V = Y(27) - (Y(13) - ((LB / 2.D0) * Y(21)))
      DBSR2V = Y(29) - (Y(15) + ((LB / 2.D0) * Y(23)))
      DBSL2V = Y(31) - (Y(15) - ((LB / 2.D0) * Y(23)))
C
      VBSR1V = Y(26) - (Y(14) + ((LB / 2.D0) * Y(22)))
      VBSL1V = Y(28) - (Y(14) - ((LB / 2.D0) * Y(22)))
      VBSR2V = Y(30) - (Y(16) + ((LB / 2.D0) * Y(24)))
      VBSL2V = Y(32) - (Y(16) - ((LB / 2.D0) * Y(24)))
C
      FSR1V = KSUSV * DBSR1V
      FSL1V = KSUSV * DBSL1V
      FSR2V = KSUSV * DBSR2V
      FSL2V = KSUSV * DBSL2V
C
C     ***** VERTICAL SUSPENSION VISCOUS (STUCKI) DAMPING FORCES
C
      IF(VBSR1V .GT. 0.D0) THEN
        IF(VBSR1V .LT. .0254D0) THEN
          DFSR1V = CSUSV1 * VBSR1V
        ELSE
          DFSR1V = CSUSV2 * VBSR1V + C0
        ENDIF
      ELSE
        DFSR1V = 0.D0
      ENDIF
C
      IF(VBSL1V .GT. 0.D0) THEN
        IF(VBSL1V .LT. .0254D0) THEN
          DFSL1V = CSUSV1 * VBSL1V
        ELSE
          DFSL1V = CSUSV2 * VBSL1V + C0
        ENDIF
      ELSE
        DFSL1V = 0.D0
      ENDIF
C
      IF(VBSR2V .GT. 0.D0) THEN
        IF(VBSR2V .LT. .0254D0) THEN
          DFSR2V = CSUSV1 * VBSR2V
        ELSE
          DFSR2V = CSUSV2 * VBSR2V + C0
        ENDIF
      ELSE
        DFSR2V = 0.D0
      ENDIF
C
      IF(VBSL2V .GT. 0.D0) THEN
        IF(VBSL2V .LT. .0254D0) THEN
          DFSL2V = CSUSV1 * VBSL2V
        ELSE
          DFSL2V = CSUSV2 * VBSL2V + C0
        ENDIF
      ELSE
        DFSL2V = 0.D0
      ENDIF
C
C     ***** VERTICAL SUSPENSION CLEARANCE SPRINGS
C     ***** REPAIR: DBSR1V/CSVT/-CSVC (PRINTED DBSR2V, CSV1, -CSV1,
C     ***** -CSV); STRAY ENDIF AFTER THE CFSL1V BLOCK REMOVED
C
      IF(DBSR1V .GT. CSVT .OR. DBSR1V .LT. -CSVC) THEN
        CFSR1V = KSUSCV * DBSR1V
      ELSE
        CFSR1V = 0.D0
      ENDIF
C
      IF(DBSL1V .GT. CSVT .OR. DBSL1V .LT. -CSVC) THEN
        CFSL1V = KSUSCV * DBSL1V
      ELSE
        CFSL1V = 0.D0
      ENDIF
C
      IF(DBSR2V .GT. CSVT .OR. DBSR2V .LT. -CSVC) THEN
        CFSR2V = KSUSCV * DBSR2V
      ELSE
        CFSR2V = 0.D0
      ENDIF
C
      IF(DBSL2V .GT. CSVT .OR. DBSL2V .LT. -CSVC) THEN
        CFSL2V = KSUSCV * DBSL2V
      ELSE
        CFSL2V = 0.D0
      ENDIF
C
C     ***** VERTICAL FRICTION SPRINGS ('ZOLD' MEMORIES)
C
      FTEMR1 = KSUSFV * (DBSR1V + ZR1OLD)
      FTEML1 = KSUSFV * (DBSL1V + ZL1OLD)
      FTEMR2 = KSUSFV * (DBSR2V + ZR2OLD)
      FTEML2 = KSUSFV * (DBSL2V + ZL2OLD)
C
      IF(VBSR1V .GT. 0.D0) THEN
        SINR1V = 1.D0
      ELSE
        SINR1V = -1.D0
      ENDIF
C
      IF(VBSL1V .GT. 0.D0) THEN
        SINL1V = 1.D0
      ELSE
        SINL1V = -1.D0
      ENDIF
C
      IF(VBSR2V .GT. 0.D0) THEN
        SINR2V = 1.D0
      ELSE
        SINR2V = -1.D0
      ENDIF
C
      IF(VBSL2V .GT. 0.D0) THEN
        SINL2V = 1.D0
      ELSE
        SINL2V = -1.D0
      ENDIF
C
      IF(DABS(FTEMR1) .LT. FRICTV) THEN
        ZR1NEW = ZR1OLD
      ELSE
        ZR1NEW = ((SINR1V * FRICTV) / KSUSFV) - DBSR1V
      ENDIF
C
      QFSR1V = KSUSFV * (DBSR1V + ZR1NEW)
      ZR1OLD = ZR1NEW
C
      IF(DABS(FTEML1) .LT. FRICTV) THEN
        ZL1NEW = ZL1OLD
      ELSE
        ZL1NEW = ((SINL1V * FRICTV) / KSUSFV) - DBSL1V
      ENDIF
C
      QFSL1V = KSUSFV * (DBSL1V + ZL1NEW)
      ZL1OLD = ZL1NEW
C
      IF(DABS(FTEMR2) .LT. FRICTV) THEN
        ZR2NEW = ZR2OLD
      ELSE
        ZR2NEW = ((SINR2V * FRICTV) / KSUSFV) - DBSR2V
      ENDIF
C
      QFSR2V = KSUSFV * (DBSR2V + ZR2NEW)
      ZR2OLD = ZR2NEW
C
      IF(DABS(FTEML2) .LT. FRICTV) THEN
        ZL2NEW = ZL2OLD
      ELSE
        ZL2NEW = ((SINL2V * FRICTV) / KSUSFV) - DBSL2V
      ENDIF
C
      QFSL2V = KSUSFV * (DBSL2V + ZL2NEW)
      ZL2OLD = ZL2NEW
C
C     ***** WHEELSET/RAIL CONTACT FORCES
C
      DWRFR1 = (ZRFR1 - (Y(41) + ((LW / 2.D0) * Y(49))))
      DWRFL1 = (ZRFL1 - (Y(41) - ((LW / 2.D0) * Y(49))))
      DWRRR1 = (ZRRR1 - (Y(43) + ((LW / 2.D0) * Y(51))))
      DWRRL1 = (ZRRL1 - (Y(43) - ((LW / 2.D0) * Y(51))))
      DWRFR2 = (ZRFR2 - (Y(45) + ((LW / 2.D0) * Y(53))))
      DWRFL2 = (ZRFL2 - (Y(45) - ((LW / 2.D0) * Y(53))))
      DWRRR2 = (ZRRR2 - (Y(47) + ((LW / 2.D0) * Y(55))))
      DWRRL2 = (ZRRL2 - (Y(47) - ((LW / 2.D0) * Y(55))))
C
      VWRFR1 = (ZRFR1D - (Y(42) + ((LW / 2.D0) * Y(50))))
      VWRFL1 = (ZRFL1D - (Y(42) - ((LW / 2.D0) * Y(50))))
      VWRRR1 = (ZRRR1D - (Y(44) + ((LW / 2.D0) * Y(52))))
      VWRRL1 = (ZRRL1D - (Y(44) - ((LW / 2.D0) * Y(52))))
      VWRFR2 = (ZRFR2D - (Y(46) + ((LW / 2.D0) * Y(54))))
      VWRFL2 = (ZRFL2D - (Y(46) - ((LW / 2.D0) * Y(54))))
      VWRRR2 = (ZRRR2D - (Y(48) + ((LW / 2.D0) * Y(56))))
      VWRRL2 = (ZRRL2D - (Y(48) - ((LW / 2.D0) * Y(56))))
C
      IF(DWRFR1 .GT. 0.D0) THEN
        FWRFR1 = KRAIL * DWRFR1 + CRAIL * VWRFR1
      ELSE
        FWRFR1 = 0.D0
      ENDIF
C
      IF(DWRFL1 .GT. 0.D0) THEN
        FWRFL1 = KRAIL * DWRFL1 + CRAIL * VWRFL1
      ELSE
        FWRFL1 = 0.D0
      ENDIF
C
      IF(DWRRR1 .GT. 0.D0) THEN
        FWRRR1 = KRAIL * DWRRR1 + CRAIL * VWRRR1
      ELSE
        FWRRR1 = 0.D0
      ENDIF
C
      IF(DWRRL1 .GT. 0.D0) THEN
        FWRRL1 = KRAIL * DWRRL1 + CRAIL * VWRRL1
      ELSE
        FWRRL1 = 0.D0
      ENDIF
C
      IF(DWRFR2 .GT. 0.D0) THEN
        FWRFR2 = KRAIL * DWRFR2 + CRAIL * VWRFR2
      ELSE
        FWRFR2 = 0.D0
      ENDIF
C
      IF(DWRFL2 .GT. 0.D0) THEN
        FWRFL2 = KRAIL * DWRFL2 + CRAIL * VWRFL2
      ELSE
        FWRFL2 = 0.D0
      ENDIF
C
      IF(DWRRR2 .GT. 0.D0) THEN
        FWRRR2 = KRAIL * DWRRR2 + CRAIL * VWRRR2
      ELSE
        FWRRR2 = 0.D0
      ENDIF
C
      IF(DWRRL2 .GT. 0.D0) THEN
        FWRRL2 = KRAIL * DWRRL2 + CRAIL * VWRRL2
      ELSE
        FWRRL2 = 0.D0
      ENDIF
C
C     ***** NOW, THE FIRST-ORDER SYSTEM IS EVALUATED
C
      V(2) = COEFF(1) * ((-COEFF(2) * QDDOT)
     2  + (FCBR1 + FCBL1 + FCBR2 + FCBL2)
     3  + (FCER1V + FCEL1V + FCER2V + FCEL2V)
     4  - (MC * GRAV))
C
      V(4) = COEFF(1) * (FCER1L + FCEL1L + FCER2L + FCEL2L)
C
      V(6) = COEFF(3) * (LCEN / 2.D0) * ((FCBR1 + FCBL1)
     2  - (FCBR2 + FCBL2) + (FCER1V + FCEL1V)
     3  - (FCER2V + FCEL2V))
C
      V(8) = COEFF(4) *
     2  ((LCB / 2.D0) * ((FCBR1 + FCBR2) - (FCBL1 + FCBL2))
     3  + (DCEN / 2.D0) * ((FCER1V + FCER2V) - (FCEL1V + FCEL2V))
     4  + LCGCAR * (-FCER1L - FCEL1L - FCER2L - FCEL2L))
C
      V(10) = (COEFF(1) / .4118D0) * ((-COEFF(2) * ZDDOT)
     2  - (STIFF * Y(9)) - (125000.D0 * Y(10)))
C
C     REPAIR: COEFF(11) MULTIPLIES THE WHOLE BRACKET (NOTES)
      V(12) = COEFF(11) * ((-TWIST * Y(11)) - (250000.D0 * Y(12))
     2  + (LCB / 2.D0) * ((FCBR1 - FCBR2) + (-FCBL1 + FCBL2))
     3  + (DCEN / 2.D0) * ((FCER1V - FCER2V) + (-FCEL1V + FCEL2V))
     4  + LCGCAR * (-FCER1L - FCEL1L + FCER2L + FCEL2L))
C
C     REPAIR: -(FCBR1 + FCBL1), -(FCBR2 + FCBL2) (NOTES)
      V(14) = COEFF(5) * (-(FCBR1 + FCBL1) - (FCER1V + FCEL1V)
     2  + (FSR1V + FSL1V) + (CFSR1V + CFSL1V)
     3  + (DFSR1V + DFSL1V) + (QFSR1V + QFSL1V)
     4  - (MB * GRAV))
C
      V(16) = COEFF(5) * (-(FCBR2 + FCBL2) - (FCER2V + FCEL2V)
     2  + (FSR2V + FSL2V) + (CFSR2V + CFSL2V)
     3  + (DFSR2V + DFSL2V) + (QFSR2V + QFSL2V)
     4  - (MB * GRAV))
C
C     REPAIR: -(FCER1L + FCEL1L), -(FCER2L + FCEL2L) (NOTES)
      V(18) = COEFF(5) * (-(FCER1L + FCEL1L)
     2  + (FSR1L + FSL1L) + (CFSR1L + CFSL1L)
     3  + (QFSR1L + QFSL1L))
C
      V(20) = COEFF(5) * (-(FCER2L + FCEL2L)
     2  + (FSR2L + FSL2L) + (CFSR2L + CFSL2L)
     3  + (QFSR2L + QFSL2L))
C
      V(22) = COEFF(6) * (LCB / 2.D0) * (FCBL1 - FCBR1)
     2  + COEFF(6) * (LB / 2.D0) * ((FSR1V - FSL1V)
     3  + (CFSR1V - CFSL1V) + (DFSR1V - DFSL1V) + (QFSR1V - QFSL1V))
     4  + COEFF(6) * (DCEN / 2.D0) * (FCEL1V - FCER1V)
     5  + COEFF(6) * LCGB * (-FCEL1L - FCER1L)
C
      V(24) = COEFF(6) * (LCB / 2.D0) * (FCBL2 - FCBR2)
     2  + COEFF(6) * (LB / 2.D0) * ((FSR2V - FSL2V)
     3  + (CFSR2V - CFSL2V) + (DFSR2V - DFSL2V) + (QFSR2V - QFSL2V))
     4  + COEFF(6) * (DCEN / 2.D0) * (FCEL2V - FCER2V)
     5  + COEFF(6) * LCGB * (-FCEL2L - FCER2L)
C
      V(42) = COEFF(9) * ((FWRFR1 + FWRFL1) - (MW * GRAV)
     2  - ((FSR1V + CFSR1V + DFSR1V + QFSR1V + MS * GRAV) / 2.D0)
     3  - ((FSL1V + CFSL1V + DFSL1V + QFSL1V + MS * GRAV) / 2.D0))
C
      V(44) = COEFF(9) * ((FWRRR1 + FWRRL1) - (MW * GRAV)
     2  - ((FSR1V + CFSR1V + DFSR1V + QFSR1V + MS * GRAV) / 2.D0)
     3  - ((FSL1V + CFSL1V + DFSL1V + QFSL1V + MS * GRAV) / 2.D0))
C
      V(46) = COEFF(9) * ((FWRFR2 + FWRFL2) - (MW * GRAV)
     2  - ((FSR2V + CFSR2V + DFSR2V + QFSR2V + MS * GRAV) / 2.D0)
     3  - ((FSL2V + CFSL2V + DFSL2V + QFSL2V + MS * GRAV) / 2.D0))
C
      V(48) = COEFF(9) * ((FWRRR2 + FWRRL2) - (MW * GRAV)
     2  - ((FSR2V + CFSR2V + DFSR2V + QFSR2V + MS * GRAV) / 2.D0)
     3  - ((FSL2V + CFSL2V + DFSL2V + QFSL2V + MS * GRAV) / 2.D0))
C
      V(50) = COEFF(10) * (LW / 2.D0) * (FWRFR1 - FWRFL1)
     2  + COEFF(10) * (LB / 2.D0)
     3  * (((FSL1V + CFSL1V + DFSL1V + QFSL1V + MS * GRAV) / 2.D0)
     4  - ((FSR1V + CFSR1V + DFSR1V + QFSR1V + MS * GRAV) / 2.D0))
C
      V(52) = COEFF(10) * (LW / 2.D0) * (FWRRR1 - FWRRL1)
     2  + COEFF(10) * (LB / 2.D0)
     3  * (((FSL1V + CFSL1V + DFSL1V + QFSL1V + MS * GRAV) / 2.D0)
     4  - ((FSR1V + CFSR1V + DFSR1V + QFSR1V + MS * GRAV) / 2.D0))
C
      V(54) = COEFF(10) * (LW / 2.D0) * (FWRFR2 - FWRFL2)
     2  + COEFF(10) * (LB / 2.D0)
     3  * (((FSL2V + CFSL2V + DFSL2V + QFSL2V + MS * GRAV) / 2.D0)
     4  - ((FSR2V + CFSR2V + DFSR2V + QFSR2V + MS * GRAV) / 2.D0))
C
      V(56) = COEFF(10) * (LW / 2.D0) * (FWRRR2 - FWRRL2)
     2  + COEFF(10) * (LB / 2.D0)
     3  * (((FSL2V + CFSL2V + DFSL2V + QFSL2V + MS * GRAV) / 2.D0)
     4  - ((FSR2V + CFSR2V + DFSR2V + QFSR2V + MS * GRAV) / 2.D0))
C
      V(26) = ((V(42) + ((LB / 2.D0) * V(50)))
     2  + (V(44) + ((LB / 2.D0) * V(52)))) / 2.D0
C
      V(28) = ((V(42) - ((LB / 2.D0) * V(50)))
     2  + (V(44) - ((LB / 2.D0) * V(52)))) / 2.D0
C
      V(30) = ((V(46) + ((LB / 2.D0) * V(54)))
     2  + (V(48) + ((LB / 2.D0) * V(56)))) / 2.D0
C
C     REPAIR: ONE ')' ADDED, SAME SHAPE AS V(26)..V(30) (NOTES)
      V(32) = ((V(46) - ((LB / 2.D0) * V(54)))
     2  + (V(48) - ((LB / 2.D0) * V(56)))) / 2.D0
C
      V(34) = ((V(42) + ((LB / 2.D0) * V(50)))
     2  - (V(44) + ((LB / 2.D0) * V(52)))) / LS
C
      V(36) = ((V(42) - ((LB / 2.D0) * V(50)))
     2  - (V(44) - ((LB / 2.D0) * V(52)))) / LS
C
      V(38) = ((V(46) + ((LB / 2.D0) * V(54)))
     2  - (V(48) + ((LB / 2.D0) * V(56)))) / LS
C
      V(40) = ((V(46) - ((LB / 2.D0) * V(54)))
     2  - (V(48) - ((LB / 2.D0) * V(56)))) / LS
C
      ZDDOT = V(2)
      QDDOT = V(10)
C
      RETURN
      END
C
C=======================================================================
C     RANDOM RAIL INPUT, FRONT WHEELSET OF TRUCK 1 (R. H. FRIES, 1986)
C     (RAILR1, RAILF2, RAILR2 ARE IDENTICAL COPIES WITH OWN STATE)
C=======================================================================
      SUBROUTINE RAILF1(V,ITRACK,DT,A,AMP,WLENG,SEED,YL,YR,YLDD,YRDD,
     2 YLD,YRD)
      IMPLICIT REAL*8(A - H, O - Z)
C
C     This subroutine computes the random vertical alignment of
C     left and right rails. The subroutine implements equations
C     2-4 and 2-5 in "Guideway-Suspension Tradeoffs in Rail Vehicle
C     Systems," by R. C. White, et al., Arizona State University
C     Report ERC-R-78035, January, 1978.
C     Shape filter X(T+DT) = P*X(T) + Q*U(T), P = state transition
C     matrix, Q = forcing matrix, U = Gaussian inputs (GAUSS, RAN).
C     Input: V speed (m/s), ITRACK track class 4, 5 or 6, DT sample
C     interval (s), A semi gauge (m), AMP sine amplitude (m), WLENG
C     sine wavelength (m), SEED REAL*8 random seed.
C     Output: YL, YLD, YLDD left rail and derivatives; YR, YRD, YRDD
C     right rail and derivatives.
C     Repairs: BOMEGB/BOMEGRS/OMEGRS/OMEGRD read as BOMEGS/OMEGS/
C     OMEGD; E35 as in the notes (J5); init-block lines printed with
C     a leading C are code (J4).
C
      DIMENSION RN(2)
C     ADDED (J3): THE FILTER STATE PERSISTS BETWEEN CALLS
      SAVE
      DATA NCALL/-1/
C
C     The subroutine initialization block is entered only on the
C     first subroutine call.
C
      IF (NCALL .EQ. -1) THEN
        TWOPI = 2. * ACOS(-1.)
        BOMEGC = 0.8246
        BOMEGR = 0.02061
        IF (ITRACK .EQ. 4) THEN
          BOMEGS = 1.13
          AV = 2.39E-5
        ELSEIF (ITRACK .EQ. 5) THEN
          BOMEGS = 0.821
          AV = 9.35E-6
        ELSEIF (ITRACK .EQ. 6) THEN
          BOMEGS = 0.438
          AV = 1.5E-6
        ELSE
          WRITE(6,100) ITRACK
  100     FORMAT('ITRACK = ',I2,' NOT ALLOWED.')
          STOP
        ENDIF
        C1 = SQRT(TWOPI*AV*V)/SQRT(DT*2.)
        C2 = SQRT(TWOPI*AV*V)/(A*SQRT(DT*2.))
        OMEGC = V*BOMEGC
        OMEGR = V*BOMEGR
        OMEGS = V*BOMEGS
        IF (WLENG .NE. 0.) THEN
          OMEGD = V*TWOPI/WLENG
        ELSE
          OMEGD = 0.
        ENDIF
C
C     Compute elements of the state transition matrix
C
        P11 = EXP(-OMEGR*DT)
        P12 = (EXP(-OMEGR*DT) - EXP(-OMEGC*DT))/(OMEGC - OMEGR)
        P22 = EXP(-OMEGC*DT)
        P33 = EXP(-OMEGS*DT)
        P34 = (EXP(-OMEGS*DT) - EXP(-OMEGR*DT))/(OMEGR - OMEGS)
        P35 = -OMEGC*EXP(-OMEGS*DT)/((OMEGR-OMEGS)*(OMEGC-OMEGS))
     1   -OMEGC*EXP(-OMEGR*DT)/((OMEGS-OMEGR)*(OMEGC-OMEGR))
     2   -OMEGC*EXP(-OMEGC*DT)/((OMEGS-OMEGC)*(OMEGR-OMEGC))
        P44 = EXP(-OMEGR*DT)
        P45 = (EXP(-OMEGR*DT)-EXP(-OMEGC*DT))*OMEGC/(OMEGR-OMEGC)
        P55 = EXP(-OMEGC*DT)
C
C     Compute elements of the forcing matrix Q.
C     Q = E*B
C
        E11 = (1.-EXP(-OMEGR*DT))/OMEGR
        E12 = (1.-EXP(-OMEGS*DT))/(OMEGS*(OMEGR-OMEGS))
     1   + (1.-EXP(-OMEGR*DT))/(OMEGR*(OMEGS-OMEGR))
        E22 = (1.-EXP(-OMEGC*DT))/OMEGC
        E34 = (1.-EXP(-OMEGS*DT))/(OMEGS*(OMEGR-OMEGS))
     1   + (1.-EXP(-OMEGR*DT))/(OMEGR*(OMEGS-OMEGR))
        E35 = -OMEGC*(1.-EXP(-OMEGS*DT))/(OMEGS*(OMEGR-OMEGS)
     1   *(OMEGC-OMEGS))
     2   -OMEGC*(1.-EXP(-OMEGR*DT))/(OMEGR*(OMEGS-OMEGR)
     3   *(OMEGC-OMEGR))
     4   -(1.-EXP(-OMEGC*DT))/((OMEGS-OMEGC)*(OMEGR-OMEGC))
        E44 = E11
        E45 = -OMEGC*(1.-EXP(-OMEGR*DT))/(OMEGR*(OMEGC-OMEGR))
     1   -(1.-EXP(-OMEGC*DT))/(OMEGR-OMEGC)
        E55 = E22
C
        Q11 = E12*C1*OMEGC
        Q21 = E22*C1*OMEGC
        Q32 = (E34 + E35)*C2*OMEGC
        Q42 = (E44 + E45)*C2*OMEGC
        Q52 = E55*C2*OMEGC
C
        NCALL = 0
C
C     Initialize the state variables to zero
C
        X1 = 0.
        X2 = 0.
        X3 = 0.
        X4 = 0.
        X5 = 0.
C
C     Initialize the sum squared variables to zero
C
        YLSQ = 0.
        YRSQ = 0.
      ENDIF
      NCALL = NCALL + 1
      CALL GAUSS(SEED,2,RN)
      X1 = P11*X1 + P12*X2 + Q11*RN(1)
      X2 = P22*X2 + Q21*RN(1)
      X3 = P33*X3 + P34*X4 + P35*X5 + Q32*RN(2)
      X4 = P44*X4 + P45*X5 + Q42*RN(2)
      X5 = P55*X5 + Q52*RN(2)
C
C     GET FIRST DERIVATIVES OF VERTICAL AND ALIGNMENT STATE
C     VARIABLES.
C
      X1D = -OMEGR*X1 + X2
      X2D = -OMEGC*X2 + C1*OMEGC*RN(1)
      X3D = -OMEGS*X3 + X4
C
C     Get second derivatives of vertical and alignment state
C     variables.
C
      X1DD = OMEGR**2*X1 - (OMEGR + OMEGC)*X2 + C1*OMEGC*RN(1)
      X3DD = OMEGS**2*X3 - (OMEGS + OMEGR)*X4 - OMEGC*X5
     1 + C2*OMEGC*RN(2)
C
C     Compute the discrete sine wave magnitude as a crosslevel
C     angle
C
      YDISCR = AMP*SIN(OMEGD*DT*(FLOAT(NCALL-1)))/A
      YDSD = AMP*OMEGD*COS(OMEGD*DT*(FLOAT(NCALL-1)))/A
      YDSDD = -OMEGD**2*YDISCR
C
C     Compute the rail displacements
C
      YL = X1 - A*(X3 + YDISCR)
      YLD = X1D - A*(X3D + YDSD)
      YLDD = X1DD - A*(X3DD + YDSDD)
      YR = X1 + A*(X3 + YDISCR)
      YRD = X1D + A*(X3D + YDSD)
      YRDD = X1DD + A*(X3DD + YDSDD)
      YLSQ = YLSQ + YL*YL
      YRSQ = YRSQ + YR*YR
      YLRMS = SQRT(YLSQ/FLOAT(NCALL))
      YRRMS = SQRT(YRSQ/FLOAT(NCALL))
      RETURN
      END
C
C=======================================================================
C     RAILR1 (TRUCK 1 REAR): COPY OF RAILF1; OCR LOST ITS TAIL
C=======================================================================
      SUBROUTINE RAILR1(V,ITRACK,DT,A,AMP,WLENG,SEED,YL,YR,YLDD,YRDD,
     2 YLD,YRD)
      IMPLICIT REAL*8(A - H, O - Z)
C
C     This subroutine computes the random vertical alignment of
C     left and right rails. The subroutine implements equations
C     2-4 and 2-5 in "Guideway-Suspension Tradeoffs in Rail Vehicle
C     Systems," by R. C. White, et al., Arizona State University
C     Report ERC-R-78035, January, 1978.
C     Shape filter X(T+DT) = P*X(T) + Q*U(T), P = state transition
C     matrix, Q = forcing matrix, U = Gaussian inputs (GAUSS, RAN).
C     Input: V speed (m/s), ITRACK track class 4, 5 or 6, DT sample
C     interval (s), A semi gauge (m), AMP sine amplitude (m), WLENG
C     sine wavelength (m), SEED REAL*8 random seed.
C     Output: YL, YLD, YLDD left rail and derivatives; YR, YRD, YRDD
C     right rail and derivatives.
C     Repairs: BOMEGB/BOMEGRS/OMEGRS/OMEGRD read as BOMEGS/OMEGS/
C     OMEGD; E35 as in the notes (J5); init-block lines printed with
C     a leading C are code (J4).
C
      DIMENSION RN(2)
C     ADDED (J3): THE FILTER STATE PERSISTS BETWEEN CALLS
      SAVE
      DATA NCALL/-1/
C
C     The subroutine initialization block is entered only on the
C     first subroutine call.
C
      IF (NCALL .EQ. -1) THEN
        TWOPI = 2. * ACOS(-1.)
        BOMEGC = 0.8246
        BOMEGR = 0.02061
        IF (ITRACK .EQ. 4) THEN
          BOMEGS = 1.13
          AV = 2.39E-5
        ELSEIF (ITRACK .EQ. 5) THEN
          BOMEGS = 0.821
          AV = 9.35E-6
        ELSEIF (ITRACK .EQ. 6) THEN
          BOMEGS = 0.438
          AV = 1.5E-6
        ELSE
          WRITE(6,100) ITRACK
  100     FORMAT('ITRACK = ',I2,' NOT ALLOWED.')
          STOP
        ENDIF
        C1 = SQRT(TWOPI*AV*V)/SQRT(DT*2.)
        C2 = SQRT(TWOPI*AV*V)/(A*SQRT(DT*2.))
        OMEGC = V*BOMEGC
        OMEGR = V*BOMEGR
        OMEGS = V*BOMEGS
        IF (WLENG .NE. 0.) THEN
          OMEGD = V*TWOPI/WLENG
        ELSE
          OMEGD = 0.
        ENDIF
C
C     Compute elements of the state transition matrix
C
        P11 = EXP(-OMEGR*DT)
        P12 = (EXP(-OMEGR*DT) - EXP(-OMEGC*DT))/(OMEGC - OMEGR)
        P22 = EXP(-OMEGC*DT)
        P33 = EXP(-OMEGS*DT)
        P34 = (EXP(-OMEGS*DT) - EXP(-OMEGR*DT))/(OMEGR - OMEGS)
        P35 = -OMEGC*EXP(-OMEGS*DT)/((OMEGR-OMEGS)*(OMEGC-OMEGS))
     1   -OMEGC*EXP(-OMEGR*DT)/((OMEGS-OMEGR)*(OMEGC-OMEGR))
     2   -OMEGC*EXP(-OMEGC*DT)/((OMEGS-OMEGC)*(OMEGR-OMEGC))
        P44 = EXP(-OMEGR*DT)
        P45 = (EXP(-OMEGR*DT)-EXP(-OMEGC*DT))*OMEGC/(OMEGR-OMEGC)
        P55 = EXP(-OMEGC*DT)
C
C     Compute elements of the forcing matrix Q.
C     Q = E*B
C
        E11 = (1.-EXP(-OMEGR*DT))/OMEGR
        E12 = (1.-EXP(-OMEGS*DT))/(OMEGS*(OMEGR-OMEGS))
     1   + (1.-EXP(-OMEGR*DT))/(OMEGR*(OMEGS-OMEGR))
        E22 = (1.-EXP(-OMEGC*DT))/OMEGC
        E34 = (1.-EXP(-OMEGS*DT))/(OMEGS*(OMEGR-OMEGS))
     1   + (1.-EXP(-OMEGR*DT))/(OMEGR*(OMEGS-OMEGR))
        E35 = -OMEGC*(1.-EXP(-OMEGS*DT))/(OMEGS*(OMEGR-OMEGS)
     1   *(OMEGC-OMEGS))
     2   -OMEGC*(1.-EXP(-OMEGR*DT))/(OMEGR*(OMEGS-OMEGR)
     3   *(OMEGC-OMEGR))
     4   -(1.-EXP(-OMEGC*DT))/((OMEGS-OMEGC)*(OMEGR-OMEGC))
        E44 = E11
        E45 = -OMEGC*(1.-EXP(-OMEGR*DT))/(OMEGR*(OMEGC-OMEGR))
     1   -(1.-EXP(-OMEGC*DT))/(OMEGR-OMEGC)
        E55 = E22
C
        Q11 = E12*C1*OMEGC
        Q21 = E22*C1*OMEGC
        Q32 = (E34 + E35)*C2*OMEGC
        Q42 = (E44 + E45)*C2*OMEGC
        Q52 = E55*C2*OMEGC
C
        NCALL = 0
C
C     Initialize the state variables to zero
C
        X1 = 0.
        X2 = 0.
        X3 = 0.
        X4 = 0.
        X5 = 0.
C
C     Initialize the sum squared variables to zero
C
        YLSQ = 0.
        YRSQ = 0.
      ENDIF
      NCALL = NCALL + 1
      CALL GAUSS(SEED,2,RN)
      X1 = P11*X1 + P12*X2 + Q11*RN(1)
      X2 = P22*X2 + Q21*RN(1)
      X3 = P33*X3 + P34*X4 + P35*X5 + Q32*RN(2)
      X4 = P44*X4 + P45*X5 + Q42*RN(2)
      X5 = P55*X5 + Q52*RN(2)
C
C     GET FIRST DERIVATIVES OF VERTICAL AND ALIGNMENT STATE
C     VARIABLES.
C
      X1D = -OMEGR*X1 + X2
      X2D = -OMEGC*X2 + C1*OMEGC*RN(1)
      X3D = -OMEGS*X3 + X4
C
C     Get second derivatives of vertical and alignment state
C     variables.
C
      X1DD = OMEGR**2*X1 - (OMEGR + OMEGC)*X2 + C1*OMEGC*RN(1)
      X3DD = OMEGS**2*X3 - (OMEGS + OMEGR)*X4 - OMEGC*X5
     1 + C2*OMEGC*RN(2)
C
C     Compute the discrete sine wave magnitude as a crosslevel
C     angle
C
      YDISCR = AMP*SIN(OMEGD*DT*(FLOAT(NCALL-1)))/A
      YDSD = AMP*OMEGD*COS(OMEGD*DT*(FLOAT(NCALL-1)))/A
      YDSDD = -OMEGD**2*YDISCR
C
C     Compute the rail displacements
C
      YL = X1 - A*(X3 + YDISCR)
      YLD = X1D - A*(X3D + YDSD)
      YLDD = X1DD - A*(X3DD + YDSDD)
      YR = X1 + A*(X3 + YDISCR)
      YRD = X1D + A*(X3D + YDSD)
      YRDD = X1DD + A*(X3DD + YDSDD)
      YLSQ = YLSQ + YL*YL
      YRSQ = YRSQ + YR*YR
      YLRMS = SQRT(YLSQ/FLOAT(NCALL))
      YRRMS = SQRT(YRSQ/FLOAT(NCALL))
      RETURN
      END
C
C=======================================================================
C     RAILF2 (TRUCK 2 FRONT): COPY OF RAILF1; OCR LOST ITS HEAD
C=======================================================================
      SUBROUTINE RAILF2(V,ITRACK,DT,A,AMP,WLENG,SEED,YL,YR,YLDD,YRDD,
     2 YLD,YRD)
      IMPLICIT REAL*8(A - H, O - Z)
C
C     This subroutine computes the random vertical alignment of
C     left and right rails. The subroutine implements equations
C     2-4 and 2-5 in "Guideway-Suspension Tradeoffs in Rail Vehicle
C     Systems," by R. C. White, et al., Arizona State University
C     Report ERC-R-78035, January, 1978.
C     Shape filter X(T+DT) = P*X(T) + Q*U(T), P = state transition
C     matrix, Q = forcing matrix, U = Gaussian inputs (GAUSS, RAN).
C     Input: V speed (m/s), ITRACK track class 4, 5 or 6, DT sample
C     interval (s), A semi gauge (m), AMP sine amplitude (m), WLENG
C     sine wavelength (m), SEED REAL*8 random seed.
C     Output: YL, YLD, YLDD left rail and derivatives; YR, YRD, YRDD
C     right rail and derivatives.
C     Repairs: BOMEGB/BOMEGRS/OMEGRS/OMEGRD read as BOMEGS/OMEGS/
C     OMEGD; E35 as in the notes (J5); init-block lines printed with
C     a leading C are code (J4).
C
      DIMENSION RN(2)
C     ADDED (J3): THE FILTER STATE PERSISTS BETWEEN CALLS
      SAVE
      DATA NCALL/-1/
C
C     The subroutine initialization block is entered only on the
C     first subroutine call.
C
      IF (NCALL .EQ. -1) THEN
        TWOPI = 2. * ACOS(-1.)
        BOMEGC = 0.8246
        BOMEGR = 0.02061
        IF (ITRACK .EQ. 4) THEN
          BOMEGS = 1.13
          AV = 2.39E-5
        ELSEIF (ITRACK .EQ. 5) THEN
          BOMEGS = 0.821
          AV = 9.35E-6
        ELSEIF (ITRACK .EQ. 6) THEN
          BOMEGS = 0.438
          AV = 1.5E-6
        ELSE
          WRITE(6,100) ITRACK
  100     FORMAT('ITRACK = ',I2,' NOT ALLOWED.')
          STOP
        ENDIF
        C1 = SQRT(TWOPI*AV*V)/SQRT(DT*2.)
        C2 = SQRT(TWOPI*AV*V)/(A*SQRT(DT*2.))
        OMEGC = V*BOMEGC
        OMEGR = V*BOMEGR
        OMEGS = V*BOMEGS
        IF (WLENG .NE. 0.) THEN
          OMEGD = V*TWOPI/WLENG
        ELSE
          OMEGD = 0.
        ENDIF
C
C     Compute elements of the state transition matrix
C
        P11 = EXP(-OMEGR*DT)
        P12 = (EXP(-OMEGR*DT) - EXP(-OMEGC*DT))/(OMEGC - OMEGR)
        P22 = EXP(-OMEGC*DT)
        P33 = EXP(-OMEGS*DT)
        P34 = (EXP(-OMEGS*DT) - EXP(-OMEGR*DT))/(OMEGR - OMEGS)
        P35 = -OMEGC*EXP(-OMEGS*DT)/((OMEGR-OMEGS)*(OMEGC-OMEGS))
     1   -OMEGC*EXP(-OMEGR*DT)/((OMEGS-OMEGR)*(OMEGC-OMEGR))
     2   -OMEGC*EXP(-OMEGC*DT)/((OMEGS-OMEGC)*(OMEGR-OMEGC))
        P44 = EXP(-OMEGR*DT)
        P45 = (EXP(-OMEGR*DT)-EXP(-OMEGC*DT))*OMEGC/(OMEGR-OMEGC)
        P55 = EXP(-OMEGC*DT)
C
C     Compute elements of the forcing matrix Q.
C     Q = E*B
C
        E11 = (1.-EXP(-OMEGR*DT))/OMEGR
        E12 = (1.-EXP(-OMEGS*DT))/(OMEGS*(OMEGR-OMEGS))
     1   + (1.-EXP(-OMEGR*DT))/(OMEGR*(OMEGS-OMEGR))
        E22 = (1.-EXP(-OMEGC*DT))/OMEGC
        E34 = (1.-EXP(-OMEGS*DT))/(OMEGS*(OMEGR-OMEGS))
     1   + (1.-EXP(-OMEGR*DT))/(OMEGR*(OMEGS-OMEGR))
        E35 = -OMEGC*(1.-EXP(-OMEGS*DT))/(OMEGS*(OMEGR-OMEGS)
     1   *(OMEGC-OMEGS))
     2   -OMEGC*(1.-EXP(-OMEGR*DT))/(OMEGR*(OMEGS-OMEGR)
     3   *(OMEGC-OMEGR))
     4   -(1.-EXP(-OMEGC*DT))/((OMEGS-OMEGC)*(OMEGR-OMEGC))
        E44 = E11
        E45 = -OMEGC*(1.-EXP(-OMEGR*DT))/(OMEGR*(OMEGC-OMEGR))
     1   -(1.-EXP(-OMEGC*DT))/(OMEGR-OMEGC)
        E55 = E22
C
        Q11 = E12*C1*OMEGC
        Q21 = E22*C1*OMEGC
        Q32 = (E34 + E35)*C2*OMEGC
        Q42 = (E44 + E45)*C2*OMEGC
        Q52 = E55*C2*OMEGC
C
        NCALL = 0
C
C     Initialize the state variables to zero
C
        X1 = 0.
        X2 = 0.
        X3 = 0.
        X4 = 0.
        X5 = 0.
C
C     Initialize the sum squared variables to zero
C
        YLSQ = 0.
        YRSQ = 0.
      ENDIF
      NCALL = NCALL + 1
      CALL GAUSS(SEED,2,RN)
      X1 = P11*X1 + P12*X2 + Q11*RN(1)
      X2 = P22*X2 + Q21*RN(1)
      X3 = P33*X3 + P34*X4 + P35*X5 + Q32*RN(2)
      X4 = P44*X4 + P45*X5 + Q42*RN(2)
      X5 = P55*X5 + Q52*RN(2)
C
C     GET FIRST DERIVATIVES OF VERTICAL AND ALIGNMENT STATE
C     VARIABLES.
C
      X1D = -OMEGR*X1 + X2
      X2D = -OMEGC*X2 + C1*OMEGC*RN(1)
      X3D = -OMEGS*X3 + X4
C
C     Get second derivatives of vertical and alignment state
C     variables.
C
      X1DD = OMEGR**2*X1 - (OMEGR + OMEGC)*X2 + C1*OMEGC*RN(1)
      X3DD = OMEGS**2*X3 - (OMEGS + OMEGR)*X4 - OMEGC*X5
     1 + C2*OMEGC*RN(2)
C
C     Compute the discrete sine wave magnitude as a crosslevel
C     angle
C
      YDISCR = AMP*SIN(OMEGD*DT*(FLOAT(NCALL-1)))/A
      YDSD = AMP*OMEGD*COS(OMEGD*DT*(FLOAT(NCALL-1)))/A
      YDSDD = -OMEGD**2*YDISCR
C
C     Compute the rail displacements
C
      YL = X1 - A*(X3 + YDISCR)
      YLD = X1D - A*(X3D + YDSD)
      YLDD = X1DD - A*(X3DD + YDSDD)
      YR = X1 + A*(X3 + YDISCR)
      YRD = X1D + A*(X3D + YDSD)
      YRDD = X1DD + A*(X3DD + YDSDD)
      YLSQ = YLSQ + YL*YL
      YRSQ = YRSQ + YR*YR
      YLRMS = SQRT(YLSQ/FLOAT(NCALL))
      YRRMS = SQRT(YRSQ/FLOAT(NCALL))
      RETURN
      END
C
C=======================================================================
C     RAILR2 (TRUCK 2 REAR): AS PRINTED = RAILF1 (NCALL/,-1/ FIXED)
C=======================================================================
      SUBROUTINE RAILR2(V,ITRACK,DT,A,AMP,WLENG,SEED,YL,YR,YLDD,YRDD,
     2 YLD,YRD)
      IMPLICIT REAL*8(A - H, O - Z)
C
C     This subroutine computes the random vertical alignment of
C     left and right rails. The subroutine implements equations
C     2-4 and 2-5 in "Guideway-Suspension Tradeoffs in Rail Vehicle
C     Systems," by R. C. White, et al., Arizona State University
C     Report ERC-R-78035, January, 1978.
C     Shape filter X(T+DT) = P*X(T) + Q*U(T), P = state transition
C     matrix, Q = forcing matrix, U = Gaussian inputs (GAUSS, RAN).
C     Input: V speed (m/s), ITRACK track class 4, 5 or 6, DT sample
C     interval (s), A semi gauge (m), AMP sine amplitude (m), WLENG
C     sine wavelength (m), SEED REAL*8 random seed.
C     Output: YL, YLD, YLDD left rail and derivatives; YR, YRD, YRDD
C     right rail and derivatives.
C     Repairs: BOMEGB/BOMEGRS/OMEGRS/OMEGRD read as BOMEGS/OMEGS/
C     OMEGD; E35 as in the notes (J5); init-block lines printed with
C     a leading C are code (J4).
C
      DIMENSION RN(2)
C     ADDED (J3): THE FILTER STATE PERSISTS BETWEEN CALLS
      SAVE
      DATA NCALL/-1/
C
C     The subroutine initialization block is entered only on the
C     first subroutine call.
C
      IF (NCALL .EQ. -1) THEN
        TWOPI = 2. * ACOS(-1.)
        BOMEGC = 0.8246
        BOMEGR = 0.02061
        IF (ITRACK .EQ. 4) THEN
          BOMEGS = 1.13
          AV = 2.39E-5
        ELSEIF (ITRACK .EQ. 5) THEN
          BOMEGS = 0.821
          AV = 9.35E-6
        ELSEIF (ITRACK .EQ. 6) THEN
          BOMEGS = 0.438
          AV = 1.5E-6
        ELSE
          WRITE(6,100) ITRACK
  100     FORMAT('ITRACK = ',I2,' NOT ALLOWED.')
          STOP
        ENDIF
        C1 = SQRT(TWOPI*AV*V)/SQRT(DT*2.)
        C2 = SQRT(TWOPI*AV*V)/(A*SQRT(DT*2.))
        OMEGC = V*BOMEGC
        OMEGR = V*BOMEGR
        OMEGS = V*BOMEGS
        IF (WLENG .NE. 0.) THEN
          OMEGD = V*TWOPI/WLENG
        ELSE
          OMEGD = 0.
        ENDIF
C
C     Compute elements of the state transition matrix
C
        P11 = EXP(-OMEGR*DT)
        P12 = (EXP(-OMEGR*DT) - EXP(-OMEGC*DT))/(OMEGC - OMEGR)
        P22 = EXP(-OMEGC*DT)
        P33 = EXP(-OMEGS*DT)
        P34 = (EXP(-OMEGS*DT) - EXP(-OMEGR*DT))/(OMEGR - OMEGS)
        P35 = -OMEGC*EXP(-OMEGS*DT)/((OMEGR-OMEGS)*(OMEGC-OMEGS))
     1   -OMEGC*EXP(-OMEGR*DT)/((OMEGS-OMEGR)*(OMEGC-OMEGR))
     2   -OMEGC*EXP(-OMEGC*DT)/((OMEGS-OMEGC)*(OMEGR-OMEGC))
        P44 = EXP(-OMEGR*DT)
        P45 = (EXP(-OMEGR*DT)-EXP(-OMEGC*DT))*OMEGC/(OMEGR-OMEGC)
        P55 = EXP(-OMEGC*DT)
C
C     Compute elements of the forcing matrix Q.
C     Q = E*B
C
        E11 = (1.-EXP(-OMEGR*DT))/OMEGR
        E12 = (1.-EXP(-OMEGS*DT))/(OMEGS*(OMEGR-OMEGS))
     1   + (1.-EXP(-OMEGR*DT))/(OMEGR*(OMEGS-OMEGR))
        E22 = (1.-EXP(-OMEGC*DT))/OMEGC
        E34 = (1.-EXP(-OMEGS*DT))/(OMEGS*(OMEGR-OMEGS))
     1   + (1.-EXP(-OMEGR*DT))/(OMEGR*(OMEGS-OMEGR))
        E35 = -OMEGC*(1.-EXP(-OMEGS*DT))/(OMEGS*(OMEGR-OMEGS)
     1   *(OMEGC-OMEGS))
     2   -OMEGC*(1.-EXP(-OMEGR*DT))/(OMEGR*(OMEGS-OMEGR)
     3   *(OMEGC-OMEGR))
     4   -(1.-EXP(-OMEGC*DT))/((OMEGS-OMEGC)*(OMEGR-OMEGC))
        E44 = E11
        E45 = -OMEGC*(1.-EXP(-OMEGR*DT))/(OMEGR*(OMEGC-OMEGR))
     1   -(1.-EXP(-OMEGC*DT))/(OMEGR-OMEGC)
        E55 = E22
C
        Q11 = E12*C1*OMEGC
        Q21 = E22*C1*OMEGC
        Q32 = (E34 + E35)*C2*OMEGC
        Q42 = (E44 + E45)*C2*OMEGC
        Q52 = E55*C2*OMEGC
C
        NCALL = 0
C
C     Initialize the state variables to zero
C
        X1 = 0.
        X2 = 0.
        X3 = 0.
        X4 = 0.
        X5 = 0.
C
C     Initialize the sum squared variables to zero
C
        YLSQ = 0.
        YRSQ = 0.
      ENDIF
      NCALL = NCALL + 1
      CALL GAUSS(SEED,2,RN)
      X1 = P11*X1 + P12*X2 + Q11*RN(1)
      X2 = P22*X2 + Q21*RN(1)
      X3 = P33*X3 + P34*X4 + P35*X5 + Q32*RN(2)
      X4 = P44*X4 + P45*X5 + Q42*RN(2)
      X5 = P55*X5 + Q52*RN(2)
C
C     GET FIRST DERIVATIVES OF VERTICAL AND ALIGNMENT STATE
C     VARIABLES.
C
      X1D = -OMEGR*X1 + X2
      X2D = -OMEGC*X2 + C1*OMEGC*RN(1)
      X3D = -OMEGS*X3 + X4
C
C     Get second derivatives of vertical and alignment state
C     variables.
C
      X1DD = OMEGR**2*X1 - (OMEGR + OMEGC)*X2 + C1*OMEGC*RN(1)
      X3DD = OMEGS**2*X3 - (OMEGS + OMEGR)*X4 - OMEGC*X5
     1 + C2*OMEGC*RN(2)
C
C     Compute the discrete sine wave magnitude as a crosslevel
C     angle
C
      YDISCR = AMP*SIN(OMEGD*DT*(FLOAT(NCALL-1)))/A
      YDSD = AMP*OMEGD*COS(OMEGD*DT*(FLOAT(NCALL-1)))/A
      YDSDD = -OMEGD**2*YDISCR
C
C     Compute the rail displacements
C
      YL = X1 - A*(X3 + YDISCR)
      YLD = X1D - A*(X3D + YDSD)
      YLDD = X1DD - A*(X3DD + YDSDD)
      YR = X1 + A*(X3 + YDISCR)
      YRD = X1D + A*(X3D + YDSD)
      YRDD = X1DD + A*(X3DD + YDSDD)
      YLSQ = YLSQ + YL*YL
      YRSQ = YRSQ + YR*YR
      YLRMS = SQRT(YLSQ/FLOAT(NCALL))
      YRRMS = SQRT(YRSQ/FLOAT(NCALL))
      RETURN
      END
C
C=======================================================================
C     GAUSSIAN RANDOM NUMBERS (SUM OF 12 UNIFORMS)
C=======================================================================
      SUBROUTINE GAUSS(SEED,NPTS,V)
      IMPLICIT REAL*8(A - H, O - Z)
C
C     Subroutine GAUSS transforms a random sequence with uniform
C     probability density function into a random sequence with a
C     Gaussian probability function. The standard deviation is
C     S and the mean is AM. The random sequence is V, and it is
C     NPTS is length.
C
C     GAUSS is a modified version of a subroutine from the IBM
C     Scientific Subroutine Package.
C
      REAL*8 SEED
      DIMENSION V(NPTS)
C
C     Set the mean and standard deviation
C
      DATA AM/0./S/1./
C
      DO 20 J= 1,NPTS
        A=0.
        DO 10 I= 1,12
          CALL RAN(Y,SEED)
          A=A+Y
   10   CONTINUE
        V(J)=(A-6.)*S+AM
   20 CONTINUE
      RETURN
      END
C
C=======================================================================
C     UNIFORM RANDOM NUMBERS
C=======================================================================
      SUBROUTINE RAN(Y,SEED)
      IMPLICIT REAL*8(A - H, O - Z)
C
C     Subroutine RAN generates a random sequence with a uniform
C     probability density function.
C
      REAL*8 SEED,PI,XX
      DATA IT/0/
      IF (IT.EQ.0) PI= DACOS(-1.D0)
C     LISTING: XX=(PI+SEED)**5 .  WRITTEN OUT AS SQUARE-AND-MULTIPLY
C     (NOTES' CONVENTION); GFORTRAN -O2 WOULD EXPAND **5 AS
C     (T*T2)*T2, WHICH DIFFERS FROM THE 3RD CALL ON (J1).
      T=PI+SEED
      T2=T*T
      T4=T2*T2
      XX=T4*T
      SEED=XX-DINT(XX)
      Y=SEED
      RETURN
      END
