mode,eigenvalue
1,0.5
2,1.25
