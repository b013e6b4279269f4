"""A rospy callback that keeps a topic's messages on a test class, under its condition."""


def keep(owner, name, convert=None, append=False):
    """A callback storing each message (or convert(msg)) as owner.<name>, or appending it to the
    list owner.<name>, while holding owner.cond, and waking the threads that wait on it."""
    def callback(msg):
        value = convert(msg) if convert else msg
        with owner.cond:
            if append:
                getattr(owner, name).append(value)
            else:
                setattr(owner, name, value)
            owner.cond.notify_all()
    return callback
