# A small, fast§neyaml
frame: {width: 16p, wwww.nanwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwtiming.setup.alu_width=wwwwww÷wwwwwwwAwwwwwwfunctionaleight: 50, 4}
