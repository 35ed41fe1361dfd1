components:
  - {type: string, name: s0, n: 5, left: free, right: free}
  - {type: string, name: s1, n: 5, left: free, right: free}
  - {type: string, name: s2, n: 5, left: free, right: free}
  - {type: string, name: s3, n: 5, left: free, right: free}
  - {type: string, name: s4, n: 5, left: free, right: free}
  - {type: string, name: s5, n: 5, left: free, right: free}
  - {type: string, name: s6, n: 5, left: free, right: free}
  - {type: string, name: s7, n: 5, left: free, right: free}
  - {type: string, name: s8, n: 5, left: free, right: free}
  - {type: string, name: s9, n: 5, left: free, right: free}
  - {type: string, name: s10, n: 5, left: free, right: free}
  - {type: string, name: s11, n: 5, left: free, right: free}
solver: {max_frequency_hz: 1e-9}
