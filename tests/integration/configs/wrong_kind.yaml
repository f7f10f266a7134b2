wake: free
