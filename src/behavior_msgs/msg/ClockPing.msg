# Ping/reply for the peer clock-offset estimator (5 Hz). A ping has reply_to = 0; a reply echoes the
# ping's sender and sent time and adds the replier's clock at reply.
uint64 sender_id
uint64 reply_to
time ping_sent
time replied
