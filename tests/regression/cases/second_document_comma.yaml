name: two_documents
---
,
